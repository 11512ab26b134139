// aos_omp viscosity (textbook VscTrm), OpenMP over fluid particles, tuned schedule.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void viscosity(AosState& s) {
  const int n = static_cast<int>(s.p.size());
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i)
    if (s.p.type[i] == kFluid) aos::viscosity_of(s, i);
}

}  // namespace mps::aos_omp
