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
          M m = hn::And(b.live, hn::Lt(b.dist2, rlim2));
          if (hn::AllFalse(d, m)) return;
          // collision_pair lane by lane, du = u_i - u_j: approaching (f > 0) pairs add
          // d f (collision_mass / r^2) to what is removed.
          const V du = hn::Sub(ui, gather(b, m, s.u.data())),
                  dv = hn::Sub(vi, gather(b, m, s.v.data())),
                  dw = hn::Sub(wi, gather(b, m, s.w.data()));
          V f = hn::Add(hn::Add(hn::Mul(du, b.dx), hn::Mul(dv, b.dy)), hn::Mul(dw, b.dz));
          m = hn::And(m, hn::Gt(f, hn::Zero(d)));
          f = hn::Mul(f, hn::Div(cm, b.dist2));
          rx = add_where(m, rx, hn::Mul(b.dx, f));
          ry = add_where(m, ry, hn::Mul(b.dy, f));
          rz = add_where(m, rz, hn::Mul(b.dz, f));
        });
        store_lanes(hn::Sub(ui, rx), fluid, s.ax.data() + k, n - k);
        store_lanes(hn::Sub(vi, ry), fluid, s.ay.data() + k, n - k);
        store_lanes(hn::Sub(wi, rz), fluid, s.az.data() + k, n - k);
        store_lanes(ni, fluid, s.fluid_density.data() + k, n - k);
      },
      [&] {  // the staged velocities committed once every group has read the old ones
        const auto [lo, hi] = nlist_schedule::my_part(s, s.walls(), s.live, 8, omp_get_thread_num(),
                                                      omp_get_num_threads());
        for (int k = lo; k < hi; ++k)
          if (s.type[k] == kFluid) s.u[k] = s.ax[k], s.v[k] = s.ay[k], s.w[k] = s.az[k];
      });
  s.fluid_density_ready = true;
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
namespace mps::nlist_hwy {
MPS_HWY_DISPATCHED(NlistHwyState, collision)
}  // namespace mps::nlist_hwy
#endif
