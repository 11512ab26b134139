// nlist_avx512 pressure (MkPrs): number density over the neighbour list, w from a refined 1/r; walls the list build
// found dry (when the scene skips them) get P = 0 without a walk.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

void pressure(NlistState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const int n = s.live;
#pragma omp parallel for schedule(runtime)
  for (int k = 0; k < n; ++k) {
    if (s.type[k] == kGhost) continue;
    if (s.dry[k]) {
      s.p[k] = 0.0;
      continue;
    }
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    __m512d ni = _mm512_setzero_pd();
    for_each_listed(s, k, [&](const Block& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      ni = _mm512_mask_add_pd(ni, m, ni, simd::weight_from_inverse(m, simd::inverse_distance(b.dist2), re));
    });
    s.p[k] = pressure_of(_mm512_reduce_add_pd(ni), p.n0, p.A2, p.density);
  }
}

void inverse_distances(const double* dist2, double* out, int n) {
  for (int i = 0; i < n; i += 8) _mm512_storeu_pd(out + i, simd::inverse_distance(_mm512_loadu_pd(dist2 + i)));
}

}  // namespace mps::nlist_avx512
