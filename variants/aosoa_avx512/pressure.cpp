// aosoa_avx512 pressure (MkPrs): number density from the blocks; P kept in the AoS array and
// in the slot, where the gradient reads it 8 at a time.
#include "kernels/dry_walls.hpp"
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"

namespace mps::aosoa_avx512 {

void pressure(AosoaState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const double* x = s.p.pos.data();
  const auto wet = wet_buckets_if_skipping(p, n, s.p.type.data(), x, x + 1, x + 2, 3);
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) continue;
    const double* xi = &s.p.pos[3 * i];
    if (dry_wall(p, wet, s.p.type[i], xi[0], xi[1], xi[2])) {
      s.p.prs[i] = s.block_prs[s.slot_of[i]] = 0.0;
      continue;
    }
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    __m512d ni = _mm512_setzero_pd();
    for_each_block(s, i, xi[0], xi[1], xi[2], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      ni = _mm512_mask_add_pd(ni, m, ni, simd::weight(m, b.dist2, re));
    });
    s.p.prs[i] = pressure_of(_mm512_reduce_add_pd(ni), p.n0, p.A2, p.density);
    s.block_prs[s.slot_of[i]] = s.p.prs[i];
  }
}

}  // namespace mps::aosoa_avx512
