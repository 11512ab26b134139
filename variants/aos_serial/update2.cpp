// aos_serial correction (textbook UpPcl2), a plain loop over fluid particles.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void update2(AosState& s) {
  aos::each(s, aos::Over::fluid, [&](int i) { aos::update2_of(s, i); });
}

}  // namespace mps::aos_serial
