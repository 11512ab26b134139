// nlist_avx512 pressure (MkPrs): the equation of state over 8 particles a step, from the number
// densities collision's walk summed (the fluid's over their lists, each wall's fixed wall-wall
// part plus what the fluid's walk added to it: walls have no lists); when collision did not
// run on these positions (output steps, scenes without collision), the same walk without the
// collision test first. Walls the list build found dry (when the scene skips them) get P = 0.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/list_walk.hpp"
#include "variants/nlist_avx512/wall_sums.hpp"

namespace mps::nlist_avx512 {

namespace {

// What collision's walk sums, alone.
void sum_number_densities(NlistState& s) {
  const __m512d re = _mm512_set1_pd(s.params.re), re2 = _mm512_set1_pd(s.params.re2);
  walk_fluid_summing_walls(
      s,
      [&](int g, __mmask8 fluid, WallSums& mine) {
        __m512d ni = _mm512_setzero_pd();
        for_each_slot(s, g, fluid,
                      [&](const CandidateBatch& b) { add_number_density(mine, b, re, re2, ni); });
        _mm512_mask_storeu_pd(s.fluid_density.data() + 8 * g, fluid, ni);
      },
      [] {});
}

}  // namespace

void pressure(NlistState& s) {
  ensure_list(s);
  if (!s.fluid_density_ready) sum_number_densities(s);
  s.fluid_density_ready = false;
  const Params& p = s.params;
  const int groups = (s.live + 7) / 8;
#pragma omp parallel for schedule(static)
  for (int g = 0; g < groups; ++g) {
    const __mmask8 present = group_targets(s, g, true);
    const __mmask8 wet = without_dry_walls(s, g, present);
    const __m512d ni = _mm512_maskz_loadu_pd(wet, s.fluid_density.data() + 8 * g);
    _mm512_mask_storeu_pd(s.p.data() + 8 * g, present, group_pressure(p, wet, ni));
  }
}

void inverse_distances(const double* dist2, double* out, int n) {
  for (int i = 0; i < n; i += 8)
    _mm512_storeu_pd(out + i, simd::inverse_distance(_mm512_loadu_pd(dist2 + i)));
}

}  // namespace mps::nlist_avx512
