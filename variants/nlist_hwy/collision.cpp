// nlist_hwy collision (ChkCol): approaching listed pairs closer than rlim, a vector of fluid
// particles at a time (velocities gathered only in slots with such a pair); new velocities
// staged in a[] as the textbook does, then committed. Pressure comes next and sees the same
// positions, so the same walk sums the number densities for it: the fluid's, and each wall's
// fluid part (walls have no lists: wall_sums-inl.h).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/collision.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy/lanes-inl.h"
#include "variants/nlist_hwy/wall_sums-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {

void collision_on(NlistHwyState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const double mass = collision_mass(p.collision_coefficient, p.density, p.density);
  walk_fluid_summing_walls(
      s,
      [&](int g, int l0, unsigned lanes, WallSums& mine) HWY_ATTR {
        const D d;
        const int k = 8 * g + l0;
        const M fluid = mask_of(lanes);
        const V rlim2 = hn::Set(d, p.rlim2), cm = hn::Set(d, mass), re = hn::Set(d, p.re),
                re2 = hn::Set(d, p.re2);
        const V ui = load_lanes(s.u.data() + k, n - k), vi = load_lanes(s.v.data() + k, n - k),
                wi = load_lanes(s.w.data() + k, n - k);
        V ni = hn::Zero(d), rx = ni, ry = ni, rz = ni;
        for_each_slot(s, g, l0, lanes, [&](const Slot& b) HWY_ATTR {
          add_number_density(mine, b, re, re2, ni);
          const M m = hn::And(b.live, hn::Lt(b.dist2, rlim2));
          if (hn::AllFalse(d, m)) return;
          const V du = hn::Sub(ui, gather(b, m, s.u.data())),
                  dv = hn::Sub(vi, gather(b, m, s.v.data())),
                  dw = hn::Sub(wi, gather(b, m, s.w.data()));
          add_collision_pair(m, b.dx, b.dy, b.dz, b.dist2, du, dv, dw, cm, rx, ry, rz);
        });
        store_lanes(hn::Sub(ui, rx), fluid, s.ax.data() + k, n - k);
        store_lanes(hn::Sub(vi, ry), fluid, s.ay.data() + k, n - k);
        store_lanes(hn::Sub(wi, rz), fluid, s.az.data() + k, n - k);
        store_lanes(ni, fluid, s.fluid_density.data() + k, n - k);
      },
      [&] {  // once every group has read the old velocities
        nlist_schedule::commit_staged_velocities(s);
      });
  s.fluid_density_ready = true;
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy, NlistHwyState, collision)
#endif
