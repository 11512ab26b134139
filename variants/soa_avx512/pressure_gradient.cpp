// soa_avx512 pressure gradient (PrsGrdTrm): masked minimum, then the repulsive gradient sum.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {

void pressure_gradient(SoaState& s) {
  const Params& p = s.params;
  const double inv_density = 1.0 / p.density;
  for_each_soa_fluid_particle(s, [&](int i) {
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    __m512d lowest = _mm512_set1_pd(s.p[i]);
    for_each_block(s, i, s.x[i], s.y[i], s.z[i], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      // min(a, b) returns b when a is NaN: P_j first, so a NaN P_j is ignored as in the scalar
      // `if (P_j < Pmin)`.
      lowest = _mm512_mask_min_pd(lowest, m, gather(b, m, s.p.data()), lowest);
    });
    const __m512d pmin = _mm512_set1_pd(_mm512_reduce_min_pd(lowest));
    __m512d sx = _mm512_setzero_pd(), sy = sx, sz = sx;
    for_each_block(s, i, s.x[i], s.y[i], s.z[i], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::pressure_gradient_pair(m, b.dx, b.dy, b.dz, b.dist2, re,
                                   _mm512_sub_pd(gather(b, m, s.p.data()), pmin), sx, sy, sz);
    });
    s.ax[i] = _mm512_reduce_add_pd(sx) * inv_density * p.A3;
    s.ay[i] = _mm512_reduce_add_pd(sy) * inv_density * p.A3;
    s.az[i] = _mm512_reduce_add_pd(sz) * inv_density * p.A3;
  });
}

}  // namespace mps::soa_avx512
