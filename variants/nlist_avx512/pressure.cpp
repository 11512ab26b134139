// nlist_avx512 pressure (MkPrs): number density over the padded lists, 8 particles a step, w
// from a refined 1/r, a wall's starting from its fixed wall-wall part (its list holds only
// fluid); walls the list build found dry (when the scene skips them) get P = 0 without a walk;
// the fluid's density taken from collision's walk when it has just summed it (collision.cpp).
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

void pressure(NlistState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const int groups = (s.live + 7) / 8;
  const bool fluid_summed = s.fluid_density_ready;
  s.fluid_density_ready = false;
#pragma omp parallel for schedule(runtime)
  for (int g = 0; g < groups; ++g) {
    const __mmask8 present = group_targets(s, g, true);
    const __mmask8 wet = without_dry_walls(s, g, present);
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    // The wall-wall part by particle id (0 for the fluid).
    const __m256i ids = _mm512_castsi512_si256(_mm512_maskz_loadu_epi32(wet, s.id.data() + 8 * g));
    __m512d ni = _mm512_mask_i32gather_pd(_mm512_setzero_pd(), wet, ids, s.wall_density.data(), 8);
    __mmask8 walk = wet;
    if (fluid_summed) {
      const __mmask8 fluid = group_targets(s, g, false);
      ni = _mm512_mask_loadu_pd(ni, fluid, s.fluid_density.data() + 8 * g);
      walk &= static_cast<__mmask8>(~fluid);
    }
    if (walk) for_each_slot(s, g, walk, [&](const Block& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      ni = _mm512_mask_add_pd(ni, m, ni, simd::weight_from_inverse(m, simd::inverse_distance(b.dist2), re));
    });
    // pressure_of lane by lane: (n - n0) A2 rho where n > n0, else 0 (and 0 for dry walls).
    const __m512d n0 = _mm512_set1_pd(p.n0);
    const __mmask8 compressed = _mm512_mask_cmp_pd_mask(wet, ni, n0, _CMP_GT_OQ);
    const __m512d prs = _mm512_maskz_mul_pd(compressed, _mm512_mul_pd(_mm512_sub_pd(ni, n0), _mm512_set1_pd(p.A2)),
                                            _mm512_set1_pd(p.density));
    _mm512_mask_storeu_pd(s.p.data() + 8 * g, present, prs);
  }
}

void inverse_distances(const double* dist2, double* out, int n) {
  for (int i = 0; i < n; i += 8) _mm512_storeu_pd(out + i, simd::inverse_distance(_mm512_loadu_pd(dist2 + i)));
}

}  // namespace mps::nlist_avx512
