// aos_omp pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void pressure_output(AosState& s) {
  pressure(s);
}

}  // namespace mps::aos_omp
