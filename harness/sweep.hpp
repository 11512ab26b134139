// mps sweep: speed against accuracy. Ordinary results records, one per run, with what was varied
// and the surge-front error against Martin & Moyce and against the finest run of the sweep.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace mps {

struct SweepConfig {
  std::string kind = "dt";  // dt: the time step, from half the scene's upwards until unstable
  std::string scene = "textbook_19136";
  std::string variant = "aosoa_avx512";
  int threads = 0;             // 0: all physical cores
  std::vector<double> factors;  // of the scene's dt; empty: 0.5, 1, 1.5, 2, 3, 4, 6, 8, 12, 16
  bool until_front = false;     // stop at the last experimental point (quick) instead of the scene's end
  std::filesystem::path out;   // a new directory (default results/<date>-<time>-<host>-sweep-<kind>)
  bool progress = false;
  const std::atomic<bool>* stop = nullptr;
};

// Runs the sweep (stopping after the first unstable run); returns the exit code.
int run_sweep(const SweepConfig& config);

}  // namespace mps
