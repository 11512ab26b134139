// nlist_avx512_mixed collision (ChkCol): approaching listed pairs closer than rlim, two list
// slots a step on 16 float lanes (velocities gathered only in the rare slots with such a pair);
// new velocities staged in a[] in double as the textbook does, then committed. As in
// nlist_avx512, the same walk sums the fluid's number density for pressure (same positions).
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"
#include "variants/nlist_avx512_mixed/neighbours.hpp"

namespace mps::nlist_avx512_mixed {

void collision(NlistMixedState& s) {
  nlist_avx512::ensure_list(s);
  ensure_pairs(s, true);
  const Params& p = s.params;
  const float mass =
      static_cast<float>(collision_mass(p.collision_coefficient, p.density, p.density));
  s.fluid_density.resize(s.size());
  walk_fluid_groups(
      s,
      [&](int g, __mmask8 fluid) {
        const int k0 = 8 * g;
        const __m512 rlim2 = _mm512_set1_ps(static_cast<float>(p.rlim2)), cm = _mm512_set1_ps(mass);
        const Pair uv = own_pairs(s.uv.data(), k0);
        const __m512 wi = own_pairs(s.zw.data(), k0).b;
        const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                     re2 = _mm512_set1_ps(static_cast<float>(p.re2));
        __m512 dvx = _mm512_setzero_ps(), dvy = dvx, dvz = dvx, ni = dvx;
        for_each_slot_pair(s, g, fluid, s.zw.data(), [&](const CandidateBatch& b) {
          const __mmask16 in_range = simd16::below(b.live, b.dist2, re2);
          ni = _mm512_mask_add_ps(
              ni, in_range, ni,
              simd16::weight_from_inverse(in_range, simd16::inverse_distance(b.dist2), re));
          const __mmask16 m = simd16::below(b.live, b.dist2, rlim2);
          if (!m) return;
          const Pair vel = gather_pairs(b, m, s.uv.data());
          simd16::collision_pair(m, b.dx, b.dy, b.dz, b.dist2, _mm512_sub_ps(uv.a, vel.a),
                                 _mm512_sub_ps(uv.b, vel.b), _mm512_sub_ps(wi, b.second), cm, dvx,
                                 dvy, dvz);
        });
        const auto stage = [&](double* a, const double* u, __m512 dv) {
          _mm512_mask_storeu_pd(
              a + k0, fluid,
              _mm512_sub_pd(_mm512_maskz_loadu_pd(fluid, u + k0), fold_to_double(dv)));
        };
        stage(s.ax.data(), s.u.data(), dvx), stage(s.ay.data(), s.v.data(), dvy),
            stage(s.az.data(), s.w.data(), dvz);
        _mm512_mask_storeu_pd(s.fluid_density.data() + k0, fluid, fold_to_double(ni));
      },
      [&] { commit_staged_velocities(s); });  // once every group has read the old velocities
  s.fluid_density_ready = true;
  s.pairs = velocities_changed(s.pairs);
}

}  // namespace mps::nlist_avx512_mixed
