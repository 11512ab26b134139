// aos_omp relocation: none; the AoS layout walks the linked lists directly.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void relocate(AosState& s) {
  (void)s;
}

}  // namespace mps::aos_omp
