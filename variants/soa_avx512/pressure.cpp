// soa_avx512 pressure (MkPrs): number density over 8 gathered candidates a step.
#include "kernels/dry_walls.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {

void pressure(SoaState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const auto wet =
      wet_buckets_if_skipping(p, n, s.type.data(), s.x.data(), s.y.data(), s.z.data(), 1);
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.type[i] == kGhost) continue;
    if (dry_wall(p, wet, s.type[i], s.x[i], s.y[i], s.z[i])) {
      s.p[i] = 0.0;
      continue;
    }
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    __m512d ni = _mm512_setzero_pd();
    for_each_block(s, i, s.x[i], s.y[i], s.z[i], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      ni = _mm512_mask_add_pd(ni, m, ni, simd::weight(m, b.dist2, re));
    });
    s.p[i] = pressure_of(_mm512_reduce_add_pd(ni), p.n0, p.A2, p.density);
  }
}

}  // namespace mps::soa_avx512
