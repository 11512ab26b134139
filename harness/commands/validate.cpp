// mps validate: the physics validation checks; exit 1 on any failure.
#include "harness/validate.hpp"

#include <cstdio>
#include <memory>

#include "harness/choice.hpp"
#include "harness/commands/command.hpp"
#include "harness/progress.hpp"

namespace mps::commands {

namespace {

struct ValidateArgs {
  bool quick = false;
  std::string variant = "aos_serial";
  int threads = 1;
  std::vector<std::string> only;
};

int validate_command(const ValidateArgs& a) {
  resolve_choice(a.variant, "", a.threads);
  ValidateOptions o;
  o.threads = a.threads;
  o.only = a.only;
  o.quick = a.quick;
  o.scenes_dir = scenes_dir();
  o.data_dir = data_dir();
  o.variant = a.variant;
  o.progress = progress_wanted();
  int failed = 0;
  o.report = [&failed](const CheckResult& r) {
    std::printf("%s  %s\n      %s\n      bound: %s\n", r.pass ? "PASS" : "FAIL", r.name.c_str(),
                r.figure.c_str(), r.bound.c_str());
    if (!r.detail.empty()) std::printf("%s", r.detail.c_str());
    std::fflush(stdout);
    failed += r.pass ? 0 : 1;
  };
  std::vector<CheckResult> all = validate(o);
  std::printf("%zu passed, %d failed\n", all.size() - failed, failed);
  return failed ? kFailedCheck : kOk;
}

std::string validation_groups() {
  std::string s;
  for (const auto& g : validation_group_list()) s += (s.empty() ? "" : ", ") + g;
  return s;
}

}  // namespace

Command add_validate(CLI::App& app) {
  auto args = std::make_shared<ValidateArgs>();
  auto* sub = app.add_subcommand("validate", "physics validation; exit 1 on any failure");
  sub->add_flag("--quick", args->quick, "fewer experimental points and shorter runs, same bounds");
  sub->add_option("--variant", args->variant, "variant to validate (default aos_serial)");
  sub->add_option("--threads", args->threads, "OpenMP threads (default 1)")->check(kPositive);
  sub->add_option("--only", args->only, "run only these checks: " + validation_groups())
      ->check(CLI::IsMember(validation_group_list()));
  return {sub, [args] { return validate_command(*args); }};
}

}  // namespace mps::commands
