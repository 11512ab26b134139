// aos_omp pressure (textbook MkPrs), OpenMP over non-ghost particles, tuned schedule.
#include "kernels/dry_walls.hpp"
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void pressure(AosState& s) {
  const int n = static_cast<int>(s.p.size());
  const double* x = s.p.pos.data();
  const auto wet = wet_buckets_if_skipping(s.params, n, s.p.type.data(), x, x + 1, x + 2, 3);
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) continue;
    if (dry_wall(s.params, wet, s.p.type[i], x[3 * i], x[3 * i + 1], x[3 * i + 2]))
      s.p.prs[i] = 0.0;
    else
      aos::pressure_of(s, i);
  }
}

}  // namespace mps::aos_omp
