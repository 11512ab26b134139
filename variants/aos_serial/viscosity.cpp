// aos_serial viscosity (textbook VscTrm), a plain loop over fluid particles.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void viscosity(AosState& s) {
  const int n = static_cast<int>(s.p.size());
  for (int i = 0; i < n; ++i)
    if (s.p.type[i] == kFluid) aos::viscosity_of(s, i);
}

}  // namespace mps::aos_serial
