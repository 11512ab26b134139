// The calling thread's phase listener (kernels/phase.hpp), out of line.
#include "kernels/phase.hpp"

namespace mps {

PhaseListener*& phase_listener() {
  thread_local PhaseListener* listener = nullptr;
  return listener;
}

}  // namespace mps
