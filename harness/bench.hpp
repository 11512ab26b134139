// mps bench: full simulations for every requested (variant, tuning, threads), one JSONL record
// per measurement, flushed at once, with the machine context beside them.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "harness/choice.hpp"
#include "kernels/particles.hpp"

namespace mps {

struct BenchConfig {
  std::string scene = "dambreak_41352";
  std::vector<std::string> variants;  // empty: every available
  std::vector<std::string> tunings;   // empty: each variant's default; "all": every tuning
  std::vector<int> threads;           // empty: 1, 2, 4, ... and the physical core count
  std::vector<std::string> isas;  // dispatched variants: each of these targets (empty: the best)
  // Hybrid MPI variants: one run per rank count, each its own mpirun job whose results
  // directory lands in mpi/ and whose record joins runs.jsonl (empty: this process's ranks).
  std::vector<int> ranks;
  long steps = 2000;
  int repeat = 1;
  std::filesystem::path out;     // a new directory (default results/<date>-<time>-<host>)
  std::filesystem::path resume;  // continue this directory instead
  bool progress = false;
  const std::atomic<bool>* stop = nullptr;
  // Request keys the user gave (scene, variants, tunings, threads, isa, ranks, steps, repeat): with
  // --resume they must agree with the stored plan.
  std::set<std::string> given;
};

// 1, 2, 4, ... below cores, then cores.
std::vector<int> default_thread_list(int cores);

// results/<date>-<time>-<host><suffix> in the source tree.
std::filesystem::path default_results_dir(const std::string& suffix = "");

// One measured full run as a results record: the first step (warm-up) timed apart, work counts
// sampled every 100 steps, status ok/unstable (with unstable_step and message)/error. observe,
// when set, is called after every step with the run's step and time, outside the timers.
struct MeasureRequest {
  std::string scene;
  const Params* params;
  const ParticleSet* initial;
  SolverChoice choice;
  long steps;
  int repeat = 0;
  bool progress = false;
  const std::atomic<bool>* stop = nullptr;
  std::function<void(long, double, Solver&)> observe;
  std::filesystem::path unstable_dir;  // where an unstable run's last state goes (empty: nowhere)
  std::string unstable_stem = "unstable";
};
nlohmann::json measure_run(const MeasureRequest& request, bool& interrupted);

// Runs the plan, stored as plan.json in the directory so that --resume DIR alone continues it;
// returns the exit code (0, 2 bad input, 130 interrupted); IoError when a write fails.
int run_bench(const BenchConfig& config);

// The summary of a directory's records (per configuration median, min, CV, speed-ups; a warning
// where the CV is above 5 %), printed by the analysis (`python -m analysis summary DIR`) with
// the suite's venv (or MPS_PYTHON); without one, prints that command instead and returns -1.
// Else the analysis's exit code.
int print_summary(const std::filesystem::path& dir);

}  // namespace mps
