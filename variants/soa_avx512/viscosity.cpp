// soa_avx512 viscosity (VscTrm): 8 gathered candidates per AVX-512 step, masked.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {

void viscosity(SoaState& s) {
  const Params& p = s.params;
  for_each_soa_fluid_particle(s, [&](int i) {
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    const __m512d ui = _mm512_set1_pd(s.u[i]), vi = _mm512_set1_pd(s.v[i]),
                  wi = _mm512_set1_pd(s.w[i]);
    __m512d sx = _mm512_setzero_pd(), sy = sx, sz = sx;
    for_each_block(s, i, s.x[i], s.y[i], s.z[i], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::viscosity_pair(m, b.dist2, re, _mm512_sub_pd(gather(b, m, s.u.data()), ui),
                           _mm512_sub_pd(gather(b, m, s.v.data()), vi),
                           _mm512_sub_pd(gather(b, m, s.w.data()), wi), sx, sy, sz);
    });
    s.ax[i] = _mm512_reduce_add_pd(sx) * p.A1;
    s.ay[i] = _mm512_reduce_add_pd(sy) * p.A1;
    s.az[i] = _mm512_reduce_add_pd(sz) * p.A1;
  });
}

}  // namespace mps::soa_avx512
