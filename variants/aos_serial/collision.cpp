// aos_serial collision (textbook ChkCol): stage every fluid particle's new velocity, then commit.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void collision(AosState& s) {
  const int n = static_cast<int>(s.p.size());
  for (int i = 0; i < n; ++i)
    if (s.p.type[i] == kFluid) aos::collision_of(s, i);
  for (int i = 0; i < n; ++i)
    if (s.p.type[i] == kFluid) aos::collision_commit(s, i);
}

}  // namespace mps::aos_serial
