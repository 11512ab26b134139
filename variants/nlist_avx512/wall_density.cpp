// nlist_avx512 walls' static number density: the wall-wall part of every wall's number density,
// summed once after the walls' first sort (walls never move); the fluid part comes from the
// fluid's walk each step (wall_sums.hpp).
#include <omp.h>

#include "variants/common/avx512.hpp"
#include "variants/nlist_avx512/kernels.hpp"

namespace mps::nlist_avx512 {

// The wall-wall part of every wall's number density, in fp64 as the pressure kernel sums it
// (from the refined 1/r), from the walls' buckets as sorted: once, since walls never move.
void sum_wall_density(NlistState& s) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  const __m512i lanes = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
  long pairs = 0;
  s.wall_density_sorted.resize(s.walls());
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : pairs)
  for (int k = 0; k < s.walls(); ++k) {
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2),
                  floor2 = _mm512_set1_pd(p.min_dist2);
    const __m512d xi = _mm512_set1_pd(s.x[k]), yi = _mm512_set1_pd(s.y[k]),
                  zi = _mm512_set1_pd(s.z[k]);
    const int b = bucket_of(p, s.x[k], s.y[k], s.z[k]);
    __m512d n = _mm512_setzero_pd();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int row = b + dz * p.nbxy + dy * p.nbx - 1;
        for (int j = start[row], end = start[row + 3]; j < end; j += 8) {
          const __mmask8 tail = simd::tail_mask(end - j);
          const __mmask8 other = _mm512_mask_cmpneq_epi64_mask(
              tail, _mm512_add_epi64(_mm512_set1_epi64(j), lanes), _mm512_set1_epi64(k));
          const __m512d dx = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.x.data() + j), xi);
          const __m512d dy2 = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.y.data() + j), yi);
          const __m512d dz2 = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.z.data() + j), zi);
          const __m512d dist2 = simd::separation2(dx, dy2, dz2, floor2);
          const __mmask8 m = simd::below(other, dist2, re2);
          n = _mm512_mask_add_pd(n, m, n,
                                 simd::weight_from_inverse(m, simd::inverse_distance(dist2), re));
          pairs += __builtin_popcount(m);
        }
      }
    s.wall_density[s.id[k]] = s.wall_density_sorted[k] = _mm512_reduce_add_pd(n);
  }
  s.static_wall_pairs = pairs;
}

}  // namespace mps::nlist_avx512
