// aos_omp collision (textbook ChkCol): stage new velocities in parallel (tuned), commit in
// parallel.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void collision(AosState& s) {
#pragma omp parallel
  {
    aos::each_shared(s, aos::Over::fluid, aos::Split::tuned,
                     [&](int i) { aos::collision_of(s, i); });
    aos::each_shared(s, aos::Over::fluid, aos::Split::even,
                     [&](int i) { aos::collision_commit(s, i); });
  }
}

}  // namespace mps::aos_omp
