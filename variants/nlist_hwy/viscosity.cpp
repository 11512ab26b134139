// nlist_hwy viscosity (VscTrm): the padded lists, a vector of fluid particles at a time,
// velocities gathered, w from 1/r.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/viscosity.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {

void viscosity_on(NlistHwyState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  walk_fluid_vectors(s, [&](int g, int l0, unsigned lanes) HWY_ATTR {
    const D d;
    const int k = 8 * g + l0;
    const M fluid = mask_of(lanes);
    const V re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2);
    const V ui = load_lanes(s.u.data() + k, n - k), vi = load_lanes(s.v.data() + k, n - k),
            wi = load_lanes(s.w.data() + k, n - k);
    V sx = hn::Zero(d), sy = sx, sz = sx;
    for_each_slot(s, g, l0, lanes, [&](const Slot& b) HWY_ATTR {
      const M m = hn::And(b.live, hn::Lt(b.dist2, re2));
      // viscosity_pair_from_inverse lane by lane: s += (u_j - u_i) w.
      const V w = weight_from_inverse(inverse_distance(b.dist2), re);
      sx = add_where(m, sx, hn::Mul(hn::Sub(gather(b, m, s.u.data()), ui), w));
      sy = add_where(m, sy, hn::Mul(hn::Sub(gather(b, m, s.v.data()), vi), w));
      sz = add_where(m, sz, hn::Mul(hn::Sub(gather(b, m, s.w.data()), wi), w));
    });
    const V a1 = hn::Set(d, p.A1);
    store_lanes(hn::Mul(sx, a1), fluid, s.ax.data() + k, n - k);
    store_lanes(hn::Mul(sy, a1), fluid, s.ay.data() + k, n - k);
    store_lanes(hn::Mul(sz, a1), fluid, s.az.data() + k, n - k);
  });
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy, NlistHwyState, viscosity)
#endif
