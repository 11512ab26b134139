// nlist_avx512 viscosity (VscTrm): the neighbour list, 8 entries a step, velocities gathered,
// w from a refined 1/r.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

void viscosity(NlistState& s) {
  const Params& p = s.params;
  const int n = s.live;
#pragma omp parallel for schedule(runtime)
  for (int k = 0; k < n; ++k) {
    if (s.type[k] != kFluid) continue;
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    const __m512d ui = _mm512_set1_pd(s.u[k]), vi = _mm512_set1_pd(s.v[k]), wi = _mm512_set1_pd(s.w[k]);
    __m512d sx = _mm512_setzero_pd(), sy = sx, sz = sx;
    for_each_listed(s, k, [&](const Block& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::viscosity_pair_from_inverse(m, simd::inverse_distance(b.dist2), re, _mm512_sub_pd(gather(b, m, s.u.data()), ui),
                           _mm512_sub_pd(gather(b, m, s.v.data()), vi),
                           _mm512_sub_pd(gather(b, m, s.w.data()), wi), sx, sy, sz);
    });
    s.ax[k] = _mm512_reduce_add_pd(sx) * p.A1;
    s.ay[k] = _mm512_reduce_add_pd(sy) * p.A1;
    s.az[k] = _mm512_reduce_add_pd(sz) * p.A1;
  }
}

}  // namespace mps::nlist_avx512
