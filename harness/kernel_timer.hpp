// The one timer hook every kernel call goes through: wall time per kernel, and the likwid
// Marker region of the same name when likwid is compiled in and the run is under likwid-perfctr.
#pragma once

#include <array>
#include <chrono>

#include "kernels/kernel_table.hpp"
#include "variants/solver.hpp"

namespace mps {

// Initialises the likwid Marker API once if running under likwid-perfctr; returns whether
// markers are live. Safe to call when likwid is not compiled in.
bool markers_init();
void markers_close();
void marker_start(Kernel k);
void marker_stop(Kernel k);

struct KernelTimes {
  std::array<double, kKernelCount> seconds{};
  std::array<long, kKernelCount> calls{};
  double total() const {
    double t = 0;
    for (double s : seconds) t += s;
    return t;
  }
};

inline void timed_run(Solver& solver, Kernel k, KernelTimes& times) {
  marker_start(k);
  const auto t0 = std::chrono::steady_clock::now();
  solver.run(k);
  const auto t1 = std::chrono::steady_clock::now();
  marker_stop(k);
  times.seconds[index(k)] += std::chrono::duration<double>(t1 - t0).count();
  times.calls[index(k)] += 1;
}

}  // namespace mps
