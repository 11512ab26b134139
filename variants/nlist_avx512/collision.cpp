// nlist_avx512 collision (ChkCol): approaching listed pairs closer than rlim, 8 fluid particles
// a step over the padded lists (velocities gathered only in the rare slots with such a pair);
// new velocities staged in a[] as the textbook does, then committed. Pressure comes next and
// sees the same positions, so the same walk sums the fluid's number density for it (in the
// order pressure would: the same values) and adds each pair with a wall to that wall's sums
// (walls have no lists: wall_sums.hpp, add_to_walls).
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/list_walk.hpp"
#include "variants/nlist_avx512/wall_sums.hpp"

namespace mps::nlist_avx512 {

void collision(NlistState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const double mass = collision_mass(p.collision_coefficient, p.density, p.density);
  const __m512d rlim2 = _mm512_set1_pd(p.rlim2), cm = _mm512_set1_pd(mass);
  const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
  walk_fluid_summing_walls(
      s,
      [&](int g, __mmask8 fluid, WallSums& mine) {
        const int k0 = 8 * g;
        __m512d ni = _mm512_setzero_pd();
        const __m512d ui = _mm512_maskz_loadu_pd(fluid, s.u.data() + k0),
                      vi = _mm512_maskz_loadu_pd(fluid, s.v.data() + k0),
                      wi = _mm512_maskz_loadu_pd(fluid, s.w.data() + k0);
        __m512d dvx = _mm512_setzero_pd(), dvy = dvx, dvz = dvx;
        const double *const u = s.u.data(), *const v = s.v.data(),
                            *const w = s.w.data();  // see for_each_slot
        for_each_slot(s, g, fluid, [&](const CandidateBatch& b) {
          add_number_density(mine, b, re, re2, ni);
          const __mmask8 m = simd::below(b.live, b.dist2, rlim2);
          if (!m) return;
          simd::collision_pair(m, b.dx, b.dy, b.dz, b.dist2, _mm512_sub_pd(ui, gather(b, m, u)),
                               _mm512_sub_pd(vi, gather(b, m, v)),
                               _mm512_sub_pd(wi, gather(b, m, w)), cm, dvx, dvy, dvz);
        });
        _mm512_mask_storeu_pd(s.ax.data() + k0, fluid, _mm512_sub_pd(ui, dvx));
        _mm512_mask_storeu_pd(s.ay.data() + k0, fluid, _mm512_sub_pd(vi, dvy));
        _mm512_mask_storeu_pd(s.az.data() + k0, fluid, _mm512_sub_pd(wi, dvz));
        _mm512_mask_storeu_pd(s.fluid_density.data() + k0, fluid, ni);
      },
      [&] { commit_staged_velocities(s); });  // once every group has read the old velocities
  s.fluid_density_ready = true;
}

}  // namespace mps::nlist_avx512
