// aos_serial pressure for output: the textbook's second MkPrs, the same code as pressure.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void pressure_output(AosState& s) {
  pressure(s);
}

}  // namespace mps::aos_serial
