// aos_serial pressure gradient (textbook PrsGrdTrm), a plain loop over fluid particles.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void pressure_gradient(AosState& s) {
  aos::each(s, aos::Over::fluid, [&](int i) { aos::pressure_gradient_of(s, i); });
}

}  // namespace mps::aos_serial
