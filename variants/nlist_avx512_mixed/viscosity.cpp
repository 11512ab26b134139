// nlist_avx512_mixed viscosity (VscTrm): two list slots a step on 16 float lanes, positions and
// velocities gathered as float pairs (3 gathers of 8 per slot instead of 6), w from a refined
// float 1/r; the sums folded and scaled in double.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"
#include "variants/nlist_avx512_mixed/neighbours.hpp"

namespace mps::nlist_avx512_mixed {

void viscosity(NlistMixedState& s) {
  ensure_pairs(s, true);
  const Params& p = s.params;
  walk_fluid_groups(s, [&](int g, __mmask8 fluid) {
    const int k0 = 8 * g;
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    const Pair uv = own_pairs(s.uv.data(), k0);
    const __m512 wi = own_pairs(s.zw.data(), k0).b;
    __m512 sx = _mm512_setzero_ps(), sy = sx, sz = sx;
    for_each_slot_pair(s, g, fluid, s.zw.data(), [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      const Pair vel = gather_pairs(b, m, s.uv.data());
      simd16::viscosity_pair_from_inverse(m, simd16::inverse_distance(b.dist2), re,
                                          _mm512_sub_ps(vel.a, uv.a), _mm512_sub_ps(vel.b, uv.b),
                                          _mm512_sub_ps(b.second, wi), sx, sy, sz);
    });
    const __m512d a1 = _mm512_set1_pd(p.A1);
    _mm512_mask_storeu_pd(s.ax.data() + k0, fluid, _mm512_mul_pd(fold_to_double(sx), a1));
    _mm512_mask_storeu_pd(s.ay.data() + k0, fluid, _mm512_mul_pd(fold_to_double(sy), a1));
    _mm512_mask_storeu_pd(s.az.data() + k0, fluid, _mm512_mul_pd(fold_to_double(sz), a1));
  });
}

}  // namespace mps::nlist_avx512_mixed
