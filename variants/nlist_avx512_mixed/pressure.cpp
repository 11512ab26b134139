// nlist_avx512_mixed pressure (MkPrs): number density over the padded lists, two slots a step on
// 16 float lanes, w from a refined float 1/r; a wall's starts from its wall-wall part (summed
// once, in double); the equation of state in double; P also written beside z for the gradient's
// gathers. Dry walls (when the scene skips them) get P = 0 without a walk; the fluid's density
// taken from collision's walk when it has just summed it (as nlist_avx512).
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"
#include "variants/nlist_avx512_mixed/neighbours.hpp"

namespace mps::nlist_avx512_mixed {

void pressure(NlistMixedState& s) {
  nlist_avx512::ensure_list(s);
  ensure_pairs(s, false);
  const Params& p = s.params;
  const int groups = (s.live + 7) / 8;
  const bool fluid_summed = s.fluid_density_ready;
  s.fluid_density_ready = false;
  prepare_claims(s, omp_get_max_threads());
#pragma omp parallel
  for_groups(s, 0, groups, [&](int g) {
    const __mmask8 present = group_targets(s, g, true);
    const __mmask8 wet = without_dry_walls(s, g, present);
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    __m512 sum = _mm512_setzero_ps();
    const __mmask8 fluid = fluid_summed ? group_targets(s, g, false) : 0;
    const __mmask8 walk = wet & static_cast<__mmask8>(~fluid);
    if (walk)
      for_each_slot_pair(s, g, walk, s.zw.data(), [&](const CandidateBatch& b) {
        const __mmask16 m = simd16::below(b.live, b.dist2, re2);
        sum = _mm512_mask_add_ps(
            sum, m, sum, simd16::weight_from_inverse(m, simd16::inverse_distance(b.dist2), re));
      });
    // The wall-wall part by particle id (0 for the fluid), plus the listed part.
    const __m256i ids = _mm512_castsi512_si256(_mm512_maskz_loadu_epi32(wet, s.id.data() + 8 * g));
    const __m512d ni = _mm512_mask_loadu_pd(
        _mm512_add_pd(
            _mm512_mask_i32gather_pd(_mm512_setzero_pd(), wet, ids, s.wall_density.data(), 8),
            fold_to_double(sum)),
        fluid, s.fluid_density.data() + 8 * g);
    const __m512d prs = group_pressure(p, wet, ni);
    _mm512_mask_storeu_pd(s.p.data() + 8 * g, present, prs);
    store_z_pressure(s, g, prs);
  });
  s.zp_stale = false;
}

void inverse_distances(const float* dist2, float* out, int n) {
  for (int i = 0; i < n; i += 16)
    _mm512_storeu_ps(out + i, simd16::inverse_distance(_mm512_loadu_ps(dist2 + i)));
}

}  // namespace mps::nlist_avx512_mixed
