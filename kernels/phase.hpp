// A phase's timer hook: work of one kernel-table row done inside another kernel's call.
#pragma once

#include "kernels/kernel_table.hpp"

namespace mps {

// What listens to phases: the harness's kernel timer, for the call it is timing (it moves a
// phase's time from the calling kernel's row to the phase's own and drives its likwid marker).
class PhaseListener {
 public:
  virtual void begin(Kernel phase) = 0;
  virtual void end(Kernel phase) = 0;

 protected:
  ~PhaseListener() = default;
};

// The calling thread's listener: set by the timer for one kernel call, null outside one.
// Defined out of line (kernels/phase.cpp, baseline code) so that an AVX-512 object holds no
// weak copy of it (tests/check_isa_isolation.sh).
PhaseListener*& phase_listener();

namespace {  // internal linkage in every object: no weak code shared across instruction sets

// Marks a scope as the work of a phase row (sort, list_build): `const Phase p(Kernel::sort);`.
// Phases nest: an inner phase's time is its own, not its parent's.
class Phase {
 public:
  explicit Phase(Kernel phase) : phase_(phase), listener_(phase_listener()) {
    if (listener_) listener_->begin(phase_);
  }
  ~Phase() {
    if (listener_) listener_->end(phase_);
  }
  Phase(const Phase&) = delete;
  Phase& operator=(const Phase&) = delete;

 private:
  Kernel phase_;
  PhaseListener* listener_;
};

}  // namespace

}  // namespace mps
