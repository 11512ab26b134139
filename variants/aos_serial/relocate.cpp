// aos_serial relocation: none; the AoS layout walks the linked lists directly.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void relocate(AosState& s) {
  (void)s;
}

}  // namespace mps::aos_serial
