// nlist_hwy_mixed collision (ChkCol): approaching listed pairs closer than rlim, two list slots
// a step on float lanes (velocities gathered only in the rare steps with such a pair); new
// velocities staged in a[] in double as the textbook does, then committed. As in nlist_hwy, the
// same walk sums the number densities for pressure: the fluid's, and each wall's fluid part.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy_mixed/collision.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy_mixed/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy_mixed::HWY_NAMESPACE {

void collision_on(NlistHwyMixedState& s) {
  nlist_hwy::ensure_list(s);
  ensure_pairs(s, true);
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const float mass =
      static_cast<float>(collision_mass(p.collision_coefficient, p.density, p.density));
  fp64::walk_fluid_summing_walls(
      s,
      [&](int g, int l0, unsigned lanes, fp64::WallSums& mine) HWY_ATTR {
        const DF d;
        const int k = 8 * g + l0;
        const VF rlim2 = hn::Set(d, static_cast<float>(p.rlim2)), cm = hn::Set(d, mass);
        const VF re = hn::Set(d, static_cast<float>(p.re)),
                 re2 = hn::Set(d, static_cast<float>(p.re2));
        const VF ui = own_first(s.uv.data(), k), vi = own_second(s.uv.data(), k);
        const VF wi = own_second(s.zw.data(), k);
        VF ni = hn::Zero(d), rx = ni, ry = ni, rz = ni;
        for_each_slot_pair(s, g, l0, lanes, s.zw.data(), [&](const Slots& b) HWY_ATTR {
          add_number_density(mine, b, re, re2, ni);
          const MF m = hn::And(b.live, hn::Lt(b.dist2, rlim2));
          if (hn::AllFalse(d, m)) return;
          VF uj, vj;
          gather_pairs(b, m, s.uv.data(), uj, vj);
          const VF du = hn::Sub(ui, uj), dv = hn::Sub(vi, vj), dw = hn::Sub(wi, b.second);
          add_collision_pair(m, b.dx, b.dy, b.dz, b.dist2, du, dv, dw, cm, rx, ry, rz);
        });
        const M fluid = fp64::mask_of(lanes);
        const auto stage = [&](double* a, const double* u, VF r) HWY_ATTR {
          fp64::store_lanes(hn::Sub(fp64::load_lanes(u + k, n - k), fold_to_double(r)), fluid,
                            a + k, n - k);
        };
        stage(s.ax.data(), s.u.data(), rx), stage(s.ay.data(), s.v.data(), ry),
            stage(s.az.data(), s.w.data(), rz);
        fp64::store_lanes(fold_to_double(ni), fluid, s.fluid_density.data() + k, n - k);
      },
      [&] {  // once every group has read the old velocities
        nlist_schedule::commit_staged_velocities(s);
      });
  s.fluid_density_ready = true;
  s.pairs = velocities_changed(s.pairs);
}

}  // namespace mps::nlist_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy_mixed, NlistHwyMixedState, collision)
#endif
