// nlist_avx512 pressure gradient (PrsGrdTrm) in one walk of the list: the masked minimum, and
// the in-range pairs (d, r^2, P_j) compacted with compress stores into a per-thread buffer; the
// gradient sum then runs over dense blocks of in-range pairs only, with 1/r from one refined
// reciprocal square root (no square root, no division).
#include <algorithm>

#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

void pressure_gradient(NlistState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const int n = s.live;
  const double inv_density = 1.0 / p.density;
  int longest = 0;
  for (int k = 0; k < n; ++k) longest = std::max(longest, s.list_end[k] - s.list_begin[k]);
#pragma omp parallel
  {
    // dx, dy, dz, r^2, P_j of the in-range pairs of one particle (room for a full last block).
    AlignedVector<double> pairs(5 * static_cast<std::size_t>(longest + 8));
    const std::size_t stride = static_cast<std::size_t>(longest + 8);
    double *cx = pairs.data(), *cy = cx + stride, *cz = cy + stride, *cd = cz + stride, *cp = cd + stride;
#pragma omp for schedule(runtime)
    for (int k = 0; k < n; ++k) {
      if (s.type[k] != kFluid) continue;
      const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
      __m512d lowest = _mm512_set1_pd(s.p[k]);
      int count = 0;
      for_each_listed(s, k, [&](const Block& b) {
        const __mmask8 m = simd::below(b.live, b.dist2, re2);
        const __m512d pj = gather(b, m, s.p.data());
        // min(a, b) returns b when a is NaN: P_j first, so a NaN P_j is ignored as in the
        // scalar `if (P_j < Pmin)`.
        lowest = _mm512_mask_min_pd(lowest, m, pj, lowest);
        _mm512_mask_compressstoreu_pd(cx + count, m, b.dx);
        _mm512_mask_compressstoreu_pd(cy + count, m, b.dy);
        _mm512_mask_compressstoreu_pd(cz + count, m, b.dz);
        _mm512_mask_compressstoreu_pd(cd + count, m, b.dist2);
        _mm512_mask_compressstoreu_pd(cp + count, m, pj);
        count += __builtin_popcount(m);
      });
      const __m512d pmin = _mm512_set1_pd(_mm512_reduce_min_pd(lowest));
      __m512d sx = _mm512_setzero_pd(), sy = sx, sz = sx;
      for (int q = 0; q < count; q += 8) {
        const __mmask8 m = simd::tail_mask(count - q);
        const __m512d inv_dist = simd::inverse_distance(_mm512_mask_loadu_pd(re2, m, cd + q));
        simd::pressure_gradient_pair_from_inverse(m, _mm512_maskz_loadu_pd(m, cx + q), _mm512_maskz_loadu_pd(m, cy + q),
                                                  _mm512_maskz_loadu_pd(m, cz + q), inv_dist, re,
                                                  _mm512_sub_pd(_mm512_maskz_loadu_pd(m, cp + q), pmin), sx, sy, sz);
      }
      s.ax[k] = _mm512_reduce_add_pd(sx) * inv_density * p.A3;
      s.ay[k] = _mm512_reduce_add_pd(sy) * inv_density * p.A3;
      s.az[k] = _mm512_reduce_add_pd(sz) * inv_density * p.A3;
    }
  }
}

}  // namespace mps::nlist_avx512
