// nlist_avx512_mixed pressure gradient (PrsGrdTrm) in one walk of the padded lists, two slots a
// step on 16 float lanes, positions and P gathered as (x, y) and (z, P) pairs (2 gathers of 8
// per slot instead of 4). nlist_avx512's one-walk form (kernels/pair_interactions.hpp,
// pressure_gradient_terms_from_inverse) with P_j - P_i in place of P_j:
// sum (P_j - Pmin) d q = a + (P_i - Pmin) b, a = sum (P_j - P_i) d q, b = sum d q, the same
// sum with far less cancellation in float; the finish in double.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"
#include "variants/nlist_avx512_mixed/neighbours.hpp"

namespace mps::nlist_avx512_mixed {

void pressure_gradient(NlistMixedState& s) {
  nlist_avx512::ensure_list(s);
  ensure_pairs(s, false);
  if (s.zp_stale) {  // the positions moved since pressure wrote (z, P)
    for (int g = 0; g < (s.live + 7) / 8; ++g)
      store_z_pressure(s, g,
                       _mm512_maskz_loadu_pd(simd::tail_mask(s.live - 8 * g), s.p.data() + 8 * g));
    s.zp_stale = false;
  }
  const Params& p = s.params;
  const double inv_density = 1.0 / p.density;
  walk_fluid_groups(s, [&](int g, __mmask8 fluid) {
    const int k0 = 8 * g;
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    const __m512 pi = own_pairs(s.zp.data(), k0).b;
    __m512 lowest = pi;
    __m512 ax = _mm512_setzero_ps(), ay = ax, az = ax, bx = ax, by = ax, bz = ax;
    for_each_slot_pair(s, g, fluid, s.zp.data(), [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      const __m512 pj = b.second;
      __m512 qx, qy, qz;
      simd16::gradient_slot(m, b.dx, b.dy, b.dz, b.dist2, re, pj, lowest, bx, by, bz, qx, qy, qz);
      const __m512 dp = _mm512_sub_ps(pj, pi);
      ax = simd16::add_product(ax, m, qx, dp), ay = simd16::add_product(ay, m, qy, dp),
      az = simd16::add_product(az, m, qz, dp);
    });
    const __m256 low8 =
        _mm256_min_ps(_mm512_castps512_ps256(lowest),
                      _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(lowest), 1)));
    const __m512d spread =
        _mm512_sub_pd(_mm512_cvtps_pd(_mm512_castps512_ps256(pi)), _mm512_cvtps_pd(low8));
    const __m512d scale = _mm512_set1_pd(inv_density * p.A3);
    const auto finish = [&](__m512 a, __m512 b) {
      return _mm512_mul_pd(
          _mm512_add_pd(fold_to_double(a), _mm512_mul_pd(spread, fold_to_double(b))), scale);
    };
    _mm512_mask_storeu_pd(s.ax.data() + k0, fluid, finish(ax, bx));
    _mm512_mask_storeu_pd(s.ay.data() + k0, fluid, finish(ay, by));
    _mm512_mask_storeu_pd(s.az.data() + k0, fluid, finish(az, bz));
  });
}

}  // namespace mps::nlist_avx512_mixed
