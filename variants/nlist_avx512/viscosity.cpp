// nlist_avx512 viscosity (VscTrm): the padded lists, 8 fluid particles a step, velocities
// gathered, w from a refined 1/r.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/list_walk.hpp"

namespace mps::nlist_avx512 {

void viscosity(NlistState& s) {
  const Params& p = s.params;
  walk_fluid_groups(s, [&](int g, __mmask8 fluid) {
    const int k0 = 8 * g;
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    const __m512d ui = _mm512_maskz_loadu_pd(fluid, s.u.data() + k0),
                  vi = _mm512_maskz_loadu_pd(fluid, s.v.data() + k0),
                  wi = _mm512_maskz_loadu_pd(fluid, s.w.data() + k0);
    __m512d sx = _mm512_setzero_pd(), sy = sx, sz = sx;
    for_each_slot(s, g, fluid, [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      simd::viscosity_pair_from_inverse(m, simd::inverse_distance(b.dist2), re,
                                        _mm512_sub_pd(gather(b, m, s.u.data()), ui),
                                        _mm512_sub_pd(gather(b, m, s.v.data()), vi),
                                        _mm512_sub_pd(gather(b, m, s.w.data()), wi), sx, sy, sz);
    });
    const __m512d a1 = _mm512_set1_pd(p.A1);
    _mm512_mask_storeu_pd(s.ax.data() + k0, fluid, _mm512_mul_pd(sx, a1));
    _mm512_mask_storeu_pd(s.ay.data() + k0, fluid, _mm512_mul_pd(sy, a1));
    _mm512_mask_storeu_pd(s.az.data() + k0, fluid, _mm512_mul_pd(sz, a1));
  });
}

}  // namespace mps::nlist_avx512
