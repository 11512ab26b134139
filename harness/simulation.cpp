// The time-step loop shared by every command that runs a simulation.
#include "harness/simulation.hpp"

#include <chrono>
#include <cstdio>

#include "harness/progress.hpp"
#include "harness/vtu_writer.hpp"

namespace mps {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

RunResult run_simulation(Solver& solver, const Params& params, const RunSettings& cfg) {
  RunResult r;
  r.particles = solver.canonical().size();
  r.fluid = solver.canonical().count(kFluid);
  std::optional<PvdSeries> series;
  if (cfg.output_every > 0 && !cfg.output_dir.empty()) {
    series.emplace(cfg.output_dir, cfg.output_stem);
    // The initial frame shows the initial pressure; untimed, and harmless to the run since
    // every step rebuilds buckets and recomputes pressure before using it.
    solver.run(Kernel::bucket);
    solver.run(Kernel::relocate);  // every neighbour kernel walks the relocated layout
    solver.run(Kernel::pressure_output);
    series->write(solver.canonical(), 0, 0.0);
    r.pvd = series->pvd_path();
  }
  // An unstable state is written where the caller said, for a look in ParaView.
  auto stop_unstable = [&](long step, double time) {
    r.unstable_step = step;
    const std::filesystem::path dir = cfg.unstable_dir.empty() ? cfg.output_dir : cfg.unstable_dir;
    if (dir.empty()) return;
    std::filesystem::create_directories(dir);
    char digits[48];
    std::snprintf(digits, sizeof digits, "_unstable_step%06ld.vtu", step);
    r.unstable_file = dir / (cfg.output_stem + digits);
    write_vtu(r.unstable_file, solver.canonical(), time);
  };
  // The initial state too: a particle started faster than sound would leave the domain within
  // the first step and turn into a ghost at rest before the guard could see its speed.
  r.instability = solver.check_stability();
  if (r.instability) {
    stop_unstable(0, 0.0);
    r.ghosts = solver.ghost_count();
    r.checksum = checksum(solver.canonical());
    return r;
  }
  ProgressBar bar(cfg.steps, cfg.progress);
  std::size_t ghosts = solver.ghost_count();
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Kernel> kernels = step_kernels(params);
  for (long step = 1; step <= cfg.steps; ++step) {
    for (Kernel k : kernels) timed_run(solver, k, r.kernels);
    const bool output_step = cfg.output_every > 0 && step % cfg.output_every == 0;
    const double time = step * params.dt;

    // The guard runs before pressure_output, which would walk a broken state's neighbours.
    auto t0 = std::chrono::steady_clock::now();
    r.instability = solver.check_stability();
    // A particle that leaves the domain becomes a ghost at rest, so an explosion that throws
    // the fluid out in one step would hide from the speed test: a splash loses a handful of
    // particles per step, never a percent of the fluid.
    const std::size_t ghosts_now = solver.ghost_count();
    const std::size_t ejected = ghosts_now - ghosts;
    ghosts = ghosts_now;
    if (!r.instability && ejected > std::max<std::size_t>(10, r.fluid / 100))
      r.instability = Instability{Instability::many,
                                  std::to_string(ejected) +
                                      " fluid particles left the domain in one step (a splash "
                                      "loses a handful): the fluid exploded"};
    r.guard_seconds += seconds_since(t0);
    if (r.instability) {
      stop_unstable(step, time);
      break;
    }
    r.steps_done = step;
    if (output_step) timed_run(solver, Kernel::pressure_output, r.kernels);
    if (output_step && series) {
      t0 = std::chrono::steady_clock::now();
      series->write(solver.canonical(), step, time);
      r.output_seconds += seconds_since(t0);
    }
    if (cfg.after_step) {
      t0 = std::chrono::steady_clock::now();
      cfg.after_step(step, time, solver);
      r.callback_seconds += seconds_since(t0);
    }
    // ghosts, not ghost_count(): a hybrid variant's count is collective, due() a rank's clock.
    if (bar.due()) bar.update(step, time, r.particles - ghosts);
    if (cfg.stop && cfg.stop->load()) {
      r.interrupted = step < cfg.steps;
      break;
    }
  }
  r.wall_seconds = seconds_since(start) - r.callback_seconds;
  bar.update(r.steps_done, r.steps_done * params.dt, r.particles - solver.ghost_count());
  bar.finish();
  r.ghosts = solver.ghost_count();
  r.checksum = checksum(solver.canonical());
  return r;
}

}  // namespace mps
