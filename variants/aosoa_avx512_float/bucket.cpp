// aosoa_avx512_float bucket build: each particle's bucket and every bucket's count; a bucket
// fuller than the capacity grows the blocks (counted, reported) instead of overrunning them.
#include <algorithm>

#include "variants/aosoa_avx512_float/kernels.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void bucket_impl(AosoaFloatState<M>& s) {
  const int n = static_cast<int>(s.size());
  const double* pos = s.p.pos.data();
  std::fill(s.count.begin(), s.count.end(), 0);
  int fullest = 0;
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) continue;
    const int b = bucket_of(s.params, pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    s.particle_bucket[i] = b;
    fullest = std::max(fullest, ++s.count[b]);
  }
  s.max_occupancy = std::max(s.max_occupancy, fullest);
  if (fullest > s.capacity) {
    ++s.overflows;
    s.allocate(fullest + AosoaFloatState<M>::kLanes);  // one spare group of headroom
  }
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(bucket)

}  // namespace mps::aosoa_avx512_float
