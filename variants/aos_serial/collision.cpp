// aos_serial collision (textbook ChkCol): stage every fluid particle's new velocity, then commit.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void collision(AosState& s) {
  aos::each(s, aos::Over::fluid, [&](int i) { aos::collision_of(s, i); });
  aos::each(s, aos::Over::fluid, [&](int i) { aos::collision_commit(s, i); });
}

}  // namespace mps::aos_serial
