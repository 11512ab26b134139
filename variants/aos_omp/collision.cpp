// aos_omp collision (textbook ChkCol): stage new velocities in parallel (tuned), commit in
// parallel.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void collision(AosState& s) {
  const int n = static_cast<int>(s.p.size());
#pragma omp parallel
  {
#pragma omp for schedule(runtime)
    for (int i = 0; i < n; ++i)
      if (s.p.type[i] == kFluid) aos::collision_of(s, i);
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
      if (s.p.type[i] == kFluid) aos::collision_commit(s, i);
  }
}

}  // namespace mps::aos_omp
