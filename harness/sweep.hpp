// mps sweep: speed against accuracy. Ordinary results records, one per run, with what was varied
// and its errors: the surge front against Martin & Moyce and against the sweep's reference run,
// the pressure field (relative L2 at fixed times), particles lost to the domain box.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace mps {

// What a sweep varies; the first point of each group is that group's reference.
//   dt         factors of the scene's dt, increasing from the first (the reference); stops
//              after the first unstable run
//   spacing    factors of l0, increasing (finest first, the reference), same geometry, dt
//              scaled with l0 (constant Courant number)
//   terms      the full model, then each "only what the scene requires" option
//   precision  the variants (fp64 first) at the origin, then again 1,000 m away
//   stability  a dt sweep (as dt) at each spacing factor: the stability map
struct SweepConfig {
  std::string kind = "dt";
  std::string scene = "textbook_19136";
  std::string variant;  // dt, spacing, terms, stability (default: the fastest fp64 one here)
  std::vector<std::string>
      variants;                  // precision (default: every available SIMD variant, fp64 first)
  int threads = 0;               // 0: all physical cores
  std::vector<double> factors;   // dt, spacing, stability (dt factors)
  std::vector<double> spacings;  // stability: factors of l0
  double offset = 1000.0;        // precision: the far origin (x = y = z), m; 0: none
  bool until_front =
      false;  // stop at the last experimental point (quick) instead of the scene's end
  std::filesystem::path out;  // a new directory (default results/<date>-<time>-<host>-sweep-<kind>)
  bool progress = false;
  const std::atomic<bool>* stop = nullptr;
};

std::vector<std::string> sweep_kinds();

// Runs the sweep; returns the exit code (0, or 130 when interrupted).
int run_sweep(const SweepConfig& config);

}  // namespace mps
