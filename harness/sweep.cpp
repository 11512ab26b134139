// The speed-against-accuracy sweeps: each point a measured run (ordinary record) plus its
// surge-front errors; the finest run of the sweep is the reference for the others.
#include "harness/sweep.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "harness/bench.hpp"
#include "harness/choice.hpp"
#include "harness/context.hpp"
#include "harness/validate.hpp"
#include "kernels/params.hpp"
#include "kernels/scene.hpp"

namespace mps {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kFrontPoints = 6;  // experimental points used (those before the far wall)

// Mean relative difference of Z at the experiment's times both runs reached.
double front_difference(const FrontComparison& run, const FrontComparison& reference) {
  double sum = 0;
  int n = 0;
  for (const FrontRow& r : run.rows)
    for (const FrontRow& q : reference.rows)
      if (r.T == q.T) sum += std::abs(r.Z_simulated - q.Z_simulated) / q.Z_simulated, ++n;
  return n ? sum / n : std::nan("");
}

}  // namespace

int run_sweep(const SweepConfig& cfg) {
  if (cfg.kind != "dt") throw BadInput("--kind " + cfg.kind + ": only dt is implemented so far");
  const fs::path dir = cfg.out.empty() ? default_results_dir("-sweep-" + cfg.kind) : cfg.out;
  if (fs::exists(dir)) throw BadInput("output directory " + dir.string() + " exists; results are never overwritten");
  const Scene base = load_scene(cfg.scene, fs::path(MPS_SOURCE_DIR) / "scenes");
  const SolverChoice choice = resolve_choice(cfg.variant, "", cfg.threads > 0 ? cfg.threads : physical_cores());
  std::vector<double> factors = cfg.factors;
  if (factors.empty()) factors = {0.5, 1, 1.5, 2, 3, 4, 6, 8, 12, 16};
  for (std::size_t k = 1; k < factors.size(); ++k)
    if (!(factors[k] > factors[k - 1])) throw BadInput("--factors must increase (the first is the reference)");
  const fs::path experiment = fs::path(MPS_SOURCE_DIR) / "scenes" / "data" / "martin_moyce_1952_a2.25in.csv";
  const ParticleSet initial = generate_particles(base);

  fs::create_directories(dir);
  std::ofstream(dir / "context.json") << machine_context({choice.threads}).dump(2) << "\n";
  std::ofstream records(dir / "runs.jsonl");
  std::printf("mps sweep: %s of %s (%zu particles) with %s, dt factors", cfg.kind.c_str(), base.name.c_str(),
              initial.size(), choice.label().c_str());
  for (double f : factors) std::printf(" %g", f);
  std::printf(" (stops after the first unstable run) -> %s\n", dir.string().c_str());

  FrontComparison reference;
  for (std::size_t k = 0; k < factors.size(); ++k) {
    Scene scene = base;
    scene.dt = base.dt * factors[k];
    const Params params = make_params(scene);
    FrontTracker tracker(scene, initial, experiment, kFrontPoints);
    // The whole scene by default: the surge's impact on the far wall is the hardest part for
    // stability, after the experiment's last point.
    const double until = cfg.until_front ? tracker.last_time() : base.end_time;
    const long steps = static_cast<long>(std::ceil(until / scene.dt - 1e-9)) + (cfg.until_front ? 2 : 0);
    std::printf("[%zu/%zu] dt = %g s (x%g), %ld steps ... ", k + 1, factors.size(), scene.dt, factors[k], steps);
    std::fflush(stdout);
    bool interrupted = false;
    json rec = measure_run({base.name, &params, &initial, choice, steps, 0, cfg.progress, cfg.stop,
                            [&](long, double t, Solver& s) { tracker.observe(t, s.canonical()); }},
                           interrupted);
    if (interrupted) {
      std::printf("interrupted: record discarded\n");
      return 130;
    }
    const FrontComparison c = tracker.compare();
    if (k == 0) reference = c;
    rec["sweep"] = {{"kind", cfg.kind}, {"factor", factors[k]}, {"dt", scene.dt}, {"spacing", scene.spacing}};
    rec["front"] = {{"points", c.rows.size()},
                    {"mean_error_experiment", c.rows.empty() ? json(nullptr) : json(c.mean_relative)},
                    {"max_error_experiment", c.rows.empty() ? json(nullptr) : json(c.max_relative)},
                    {"mean_difference_reference", k == 0 ? json(0.0) : json(front_difference(c, reference))}};
    records << rec.dump() << "\n";
    records.flush();
    if (c.rows.empty())
      std::printf("    front: no experimental point reached\n");
    else
      std::printf("    front error %.1f %% vs experiment over %zu points\n", 100 * c.mean_relative, c.rows.size());
    if (rec["status"] != "ok") {
      std::printf("stopped: %s\n", rec.value("message", std::string("error")).c_str());
      break;
    }
  }
  std::printf("results in %s\n", dir.string().c_str());
  return 0;
}

}  // namespace mps
