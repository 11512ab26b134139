// aos_serial viscosity (textbook VscTrm), a plain loop over fluid particles.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void viscosity(AosState& s) {
  aos::each(s, aos::Over::fluid, [&](int i) { aos::viscosity_of(s, i); });
}

}  // namespace mps::aos_serial
