// nlist_avx512 pressure gradient (PrsGrdTrm) in one walk of the padded lists, 8 fluid particles
// a step: sum (P_j - Pmin) d q = sum P_j d q - Pmin sum d q (q = w / r^2, from one refined
// 1/r: no square root, no division), so the minimum and both sums come from the same gathers
// (kernels/pair_interactions.hpp, pressure_gradient_terms_from_inverse).
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/list_walk.hpp"

namespace mps::nlist_avx512 {

void pressure_gradient(NlistState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const double inv_density = 1.0 / p.density;
  walk_fluid_groups(s, [&](int g, __mmask8 fluid) {
    const int k0 = 8 * g;
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    __m512d lowest = _mm512_maskz_loadu_pd(fluid, s.p.data() + k0);
    __m512d ax = _mm512_setzero_pd(), ay = ax, az = ax, bx = ax, by = ax, bz = ax;
    for_each_slot(s, g, fluid, [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      const __m512d pj = gather(b, m, s.p.data());
      __m512d qx, qy, qz;
      simd::gradient_slot(m, b.dx, b.dy, b.dz, b.dist2, re, pj, lowest, bx, by, bz, qx, qy, qz);
      ax = simd::add_product(ax, m, qx, pj), ay = simd::add_product(ay, m, qy, pj),
      az = simd::add_product(az, m, qz, pj);
    });
    const auto finish = [&](__m512d a, __m512d b) {
      return _mm512_mul_pd(
          _mm512_mul_pd(_mm512_sub_pd(a, _mm512_mul_pd(lowest, b)), _mm512_set1_pd(inv_density)),
          _mm512_set1_pd(p.A3));
    };
    _mm512_mask_storeu_pd(s.ax.data() + k0, fluid, finish(ax, bx));
    _mm512_mask_storeu_pd(s.ay.data() + k0, fluid, finish(ay, by));
    _mm512_mask_storeu_pd(s.az.data() + k0, fluid, finish(az, bz));
  });
}

}  // namespace mps::nlist_avx512
