// aos_serial pressure gradient (textbook PrsGrdTrm), a plain loop over fluid particles.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void pressure_gradient(AosState& s) {
  const int n = static_cast<int>(s.p.size());
  for (int i = 0; i < n; ++i)
    if (s.p.type[i] == kFluid) aos::pressure_gradient_of(s, i);
}

}  // namespace mps::aos_serial
