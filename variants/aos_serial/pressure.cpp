// aos_serial pressure (textbook MkPrs), a plain loop over non-ghost particles.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void pressure(AosState& s) {
  const int n = static_cast<int>(s.p.size());
  for (int i = 0; i < n; ++i)
    if (s.p.type[i] != kGhost) aos::pressure_of(s, i);
}

}  // namespace mps::aos_serial
