// The one timer hook every kernel call goes through: wall time per kernel (and per phase inside
// it), and the likwid Marker region of the same name when likwid is compiled in and the run is
// under likwid-perfctr.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>

#include "kernels/kernel_table.hpp"
#include "kernels/parallel_region.hpp"
#include "kernels/phase.hpp"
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
  // Of seconds, the part inside the OpenMP parallel regions a variant times
  // (kernels/parallel_region.hpp); the rest is the kernel's serial part.
  std::array<double, kKernelCount> parallel{};
  double total() const {
    double t = 0;
    for (double s : seconds) t += s;
    return t;
  }
};

// Times one kernel call. The phases entered during it (kernels/phase.hpp) are timed in rows
// of their own and their time taken out of the kernel's, an inner phase's out of its parent's.
class CallTimer final : public PhaseListener, public ParallelRegionListener {
 public:
  using Clock = std::chrono::steady_clock;
  CallTimer(KernelTimes& times, Kernel kernel) : times_(times), kernel_(kernel) {}
  // A region belongs to the innermost phase under way, else to the kernel called.
  void parallel_region(double seconds) override {
    const Kernel in = depth_ > 0 ? frames_[std::min(depth_, kDepth) - 1].phase : kernel_;
    times_.parallel[index(in)] += seconds;
  }
  void begin(Kernel phase) override {
    marker_start(phase);
    if (depth_ < kDepth) frames_[depth_] = {phase, Clock::now(), 0.0};
    ++depth_;
  }
  void end(Kernel phase) override {
    --depth_;
    marker_stop(phase);
    if (depth_ >= kDepth) return;  // deeper than any layout nests: counted in its parent
    const Frame& f = frames_[depth_];
    const double elapsed = std::chrono::duration<double>(Clock::now() - f.start).count();
    times_.seconds[index(phase)] += elapsed - f.inner;
    times_.calls[index(phase)] += 1;
    (depth_ > 0 ? frames_[depth_ - 1].inner : in_phases_) += elapsed;
  }
  double in_phases() const { return in_phases_; }

 private:
  struct Frame {
    Kernel phase;
    Clock::time_point start;
    double inner;
  };
  static constexpr int kDepth = 4;
  KernelTimes& times_;
  Kernel kernel_;
  Frame frames_[kDepth];
  int depth_ = 0;
  double in_phases_ = 0;
};

inline void timed_run(Solver& solver, Kernel k, KernelTimes& times) {
  CallTimer call(times, k);
  // The call's listeners, put back however the call ends (a kernel may throw).
  struct Listening {
    PhaseListener* const phases;
    ParallelRegionListener* const regions;
    explicit Listening(CallTimer& c)
        : phases(phase_listener()), regions(parallel_region_listener()) {
      phase_listener() = &c, parallel_region_listener() = &c;
    }
    ~Listening() { phase_listener() = phases, parallel_region_listener() = regions; }
    Listening(const Listening&) = delete;
    Listening& operator=(const Listening&) = delete;
  };
  double elapsed;
  {
    const Listening listening(call);
    marker_start(k);
    const auto t0 = CallTimer::Clock::now();
    solver.run(k);
    const auto t1 = CallTimer::Clock::now();
    marker_stop(k);
    elapsed = std::chrono::duration<double>(t1 - t0).count();
  }
  times.seconds[index(k)] += elapsed - call.in_phases();
  times.calls[index(k)] += 1;
}

}  // namespace mps
