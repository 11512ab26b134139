// mps check: every variant, tuning, thread count and target against aos_serial, a few steps
// from the same initial state.
#include "harness/check.hpp"

#include <cstdio>
#include <memory>

#include "harness/commands/command.hpp"
#include "harness/plan.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"

namespace mps::commands {

namespace {

struct CheckArgs {
  std::string scene = "dambreak_41352";
  long steps = 20;
  std::vector<std::string> variants, tunings;
  std::vector<int> threads;
  std::vector<std::string> isas;  // dispatched variants' targets (default: every one this CPU runs)
  int bucket_capacity = 0;
};

void print_header(const Scene& s, long steps) {
  const CheckTolerances tol = CheckTolerances::for_steps(steps);
  std::printf("mps check: %s, %ld steps from the same initial state, against aos_serial\n",
              s.name.c_str(), steps);
  std::printf(
      "tolerances: position %.0e l0, velocity %.0e and pressure %.0e of the field's "
      "largest value, identical ghost set (fp64; x%.3g for float pair arithmetic: fp32, "
      "mixed)\n\n",
      tol.position_l0, tol.velocity, tol.pressure, precision_scale("fp32"));
  if (steps > 60)
    std::printf(
        "note: over %ld steps round-off grows and the bounds grow with it; beyond about 60 "
        "steps they no longer resolve a single dropped lane in one step\n",
        steps);
}

int check_command(const CheckArgs& a) {
  Scene s = load_scene(a.scene, scenes_dir());
  const Params params = make_params(s);
  const ParticleSet initial = generate_particles(s);
  std::vector<int> threads = a.threads;
  if (threads.empty()) {
    threads = {1};
    if (physical_cores() > 1) threads.push_back(physical_cores());
  }
  const Plan plan = make_plan({a.variants, a.tunings, threads, a.isas, true, true, 1});
  if (plan.configurations.empty()) throw BadInput("nothing to check: no available variant matches");
  print_header(s, a.steps);
  const SolverChoice reference = resolve_choice("aos_serial", "", 1);
  const ParticleSet ref = run_steps(reference, params, initial, a.steps);
  std::printf("%-40s %11s %11s %11s %7s %17s %s\n", "variant/tuning/threads", "pos/l0", "velocity",
              "pressure", "ghosts", "checksum", "");
  std::printf("%-40s %11s %11s %11s %7s %016llx %s\n", reference.label().c_str(), "-", "-", "-",
              "-", static_cast<unsigned long long>(checksum(ref)), "reference");
  int failed = 0;
  for (const SolverChoice& c : plan.configurations) {
    std::vector<std::pair<std::string, double>> counters;
    const ParticleSet got = run_steps(c, params, initial, a.steps, a.bucket_capacity, &counters);
    const StateDifference d = compare_states(ref, got, params.l0);
    const bool ok = within(d, CheckTolerances::for_steps(a.steps, c.variant->info.precision));
    failed += ok ? 0 : 1;
    std::printf("%-40s %11.2e %11.2e %11.2e %7s %016llx %s", c.label().c_str(), d.position_l0,
                d.velocity, d.pressure, d.ghosts_equal ? "same" : "DIFFER",
                static_cast<unsigned long long>(d.checksum), ok ? "PASS" : "FAIL");
    for (const auto& [k, v] : counters)
      if (k == "bucket_overflows" && v > 0) std::printf("  (%g bucket overflows handled)", v);
    std::printf("\n");
    std::fflush(stdout);
  }
  for (const auto& [name, why] : plan.unavailable)
    std::printf("%-40s unavailable: %s\n", name.c_str(), why.c_str());
  std::printf("%zu passed, %d failed\n", plan.configurations.size() - failed, failed);
  return failed ? kFailedCheck : kOk;
}

}  // namespace

Command add_check(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  auto* sub =
      app.add_subcommand("check", "every variant, tuning and thread count against aos_serial");
  sub->add_option("--scene", a->scene, "scene (default dambreak_41352)");
  sub->add_option("--steps", a->steps, "steps from the initial state (default 20)")
      ->check(kPositive);
  sub->add_option("--variants", a->variants, "variants (default: every available one)")
      ->delimiter(',');
  sub->add_option("--tunings", a->tunings,
                  "tunings, space separated, or default (each variant's own) (default: all)");
  sub->add_option("--threads", a->threads, "thread counts (default: 1 and all cores)")
      ->delimiter(',')
      ->check(kPositive);
  sub->add_option("--bucket-capacity", a->bucket_capacity, "AoSoA slots per bucket to start with")
      ->check(kPositive);
  sub->add_option("--isa", a->isas,
                  "Highway variants: the targets, comma-separated (default: every one this CPU "
                  "runs)")
      ->delimiter(',');
  return {sub, [a] { return check_command(*a); }};
}

}  // namespace mps::commands
