// aos_omp pressure (textbook MkPrs), OpenMP over non-ghost particles, tuned schedule.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void pressure(AosState& s) {
  const auto wet = aos::wet_buckets(s);
#pragma omp parallel
  aos::each_shared(s, aos::Over::non_ghost, aos::Split::tuned,
                   [&](int i) { aos::pressure_unless_dry(s, wet, i); });
}

}  // namespace mps::aos_omp
