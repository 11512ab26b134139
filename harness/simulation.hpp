// The time-step loop: kernels in order through the timer hook, the stability guard, output.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "harness/kernel_timer.hpp"
#include "kernels/params.hpp"
#include "kernels/scene.hpp"
#include "variants/solver.hpp"

namespace mps {

struct RunSettings {
  long steps = 0;
  long output_every = 0;             // 0: no output files
  std::filesystem::path output_dir;  // where .vtu/.pvd go (empty: none)
  std::string output_stem = "particles";
  // Where the last state of an unstable run is written (empty: output_dir; both empty: nowhere,
  // so a run never writes where it was not told to).
  std::filesystem::path unstable_dir;
  bool progress = false;
  // Called after every completed step (validation diagnostics); not timed as a kernel.
  std::function<void(long step, double time, Solver&)> after_step;
  const std::atomic<bool>* stop = nullptr;  // set by a signal handler: stop after this step
};

struct RunResult {
  long steps_done = 0;
  double wall_seconds = 0;      // the whole loop, guard and output included, after_step not
  double callback_seconds = 0;  // time spent in after_step (diagnostics), excluded from wall
  KernelTimes kernels;
  double guard_seconds = 0, output_seconds = 0;
  std::size_t particles = 0, fluid = 0, ghosts = 0;  // fluid: at the start
  bool interrupted = false;
  std::optional<Instability> instability;  // set when the guard stopped the run
  long unstable_step = 0;
  std::filesystem::path unstable_file;  // the last state, written on instability (if asked)
  std::filesystem::path pvd;            // the series, when output was written
  std::uint64_t checksum = 0;           // of the final canonical state
};

// Runs settings.steps steps of the solver, which must already hold the initial state.
RunResult run_simulation(Solver& solver, const Params& params, const RunSettings& settings);

}  // namespace mps
