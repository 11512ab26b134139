// mps sweep: speed against accuracy, runs varying one setting with their surge-front errors.
#include "harness/sweep.hpp"

#include <memory>

#include "harness/commands/command.hpp"
#include "harness/progress.hpp"

namespace mps::commands {

namespace {

struct SweepArgs {
  SweepConfig config;
  std::string isa;
};

}  // namespace

Command add_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  SweepConfig& c = a->config;
  auto* sub = app.add_subcommand(
      "sweep", "speed against accuracy: runs varying one setting, with surge-front errors");
  sub->add_option("--kind", c.kind,
                  "what varies: dt (default; factors of dt until unstable), spacing (factors of "
                  "l0, dt scaled alike), terms (each model option), precision (the variants at "
                  "the origin and --offset away), stability (a dt sweep at each --spacings factor)")
      ->check(CLI::IsMember(sweep_kinds()));
  sub->add_option("--scene", c.scene, "a dam-break scene (default textbook_19136)");
  sub->add_option("--variant", c.variant,
                  "variant (default: the fastest fp64 variant this CPU runs)");
  sub->add_option("--variants", c.variants,
                  "precision: variants, fp64 first (default: every SIMD variant this CPU runs, "
                  "fp64 first)")
      ->delimiter(',');
  sub->add_option("--spacings", c.spacings,
                  "stability: factors of l0, increasing (default 1,1.25,2.5)")
      ->delimiter(',')
      ->check(kPositive);
  sub->add_option("--offset", c.offset,
                  "precision: also run with the tank moved this far along x, y and z, m (default "
                  "1000; 0: no)");
  sub->add_option("--threads", c.threads, "threads (default all cores)")->check(kPositive);
  add_isa_option(*sub, a->isa);
  sub->add_option("--factors", c.factors,
                  "increasing, the first is the reference: dt factors (default "
                  "0.5,1,1.5,2,3,4,6,8,12,16) or, for spacing, l0 factors (default "
                  "0.5,0.625,1,1.25,2.5)")
      ->delimiter(',')
      ->check(kPositive);
  sub->add_flag("--until-front", c.until_front,
                "stop each run at the experiment's last point before the far wall (default: the "
                "scene's end)");
  sub->add_option("--out", c.out,
                  "new results directory (default results/<date>-<time>-<host>-sweep-<kind>)");
  return {sub, [a] {
            export_isa(a->isa);
            a->config.progress = progress_wanted();
            a->config.stop = stop_on_signals();
            return run_sweep(a->config);
          }};
}

}  // namespace mps::commands
