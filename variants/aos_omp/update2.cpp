// aos_omp correction (textbook UpPcl2), OpenMP over fluid particles, static.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void update2(AosState& s) {
  const int n = static_cast<int>(s.p.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (s.p.type[i] == kFluid) aos::update2_of(s, i);
}

}  // namespace mps::aos_omp
