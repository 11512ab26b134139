// soa_avx512_float bucket build: a counting sort into the cell list (ids ascending within a
// bucket), as soa_avx512.
#include <algorithm>

#include "variants/soa_avx512_float/kernels.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void bucket_impl(SoaFloatState<M>& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  int* start = s.bucket_start.data();
  int* fill = s.bucket_fill.data();
  std::fill(s.bucket_start.begin(), s.bucket_start.end(), 0);
  for (int i = 0; i < n; ++i)
    if (s.type[i] != kGhost) ++start[bucket_of(p, s.x[i], s.y[i], s.z[i]) + 1];
  for (int b = 0; b < p.buckets; ++b) start[b + 1] += start[b];
  std::copy(start, start + p.buckets, fill);
  for (int i = 0; i < n; ++i)
    if (s.type[i] != kGhost) s.bucket_particles[fill[bucket_of(p, s.x[i], s.y[i], s.z[i])]++] = i;
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(bucket)

}  // namespace mps::soa_avx512_float
