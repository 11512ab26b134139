// aosoa_avx512 pressure gradient (PrsGrdTrm): masked minimum, then the repulsive gradient sum,
// pressures loaded 8 at a time from the slots.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {

void pressure_gradient(AosoaState& s) {
  const Params& p = s.params;
  const double inv_density = 1.0 / p.density;
  const double* prs = s.block_prs.data();
  for_each_fluid_particle(s, [&](int i) {
    const double* xi = &s.p.pos[3 * i];
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    __m512d lowest = _mm512_set1_pd(s.p.prs[i]);
    for_each_block(s, i, xi[0], xi[1], xi[2], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      // min(a, b) returns b when a is NaN: P_j first, so a NaN P_j is ignored as in the scalar
      // `if (P_j < Pmin)`.
      lowest = _mm512_mask_min_pd(lowest, m, _mm512_load_pd(prs + b.slot), lowest);
    });
    const __m512d pmin = _mm512_set1_pd(_mm512_reduce_min_pd(lowest));
    __m512d sx = _mm512_setzero_pd(), sy = sx, sz = sx;
    for_each_block(s, i, xi[0], xi[1], xi[2], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::pressure_gradient_pair(m, b.dx, b.dy, b.dz, b.dist2, re,
                                   _mm512_sub_pd(_mm512_load_pd(prs + b.slot), pmin), sx, sy, sz);
    });
    double* a = &s.p.acc[3 * i];
    a[0] = _mm512_reduce_add_pd(sx) * inv_density * p.A3;
    a[1] = _mm512_reduce_add_pd(sy) * inv_density * p.A3;
    a[2] = _mm512_reduce_add_pd(sz) * inv_density * p.A3;
  });
}

}  // namespace mps::aosoa_avx512
