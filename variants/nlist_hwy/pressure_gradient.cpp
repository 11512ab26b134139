// nlist_hwy pressure gradient (PrsGrdTrm) in one walk of the padded lists, a vector of fluid
// particles at a time: sum (P_j - Pmin) d q = sum P_j d q - Pmin sum d q (q = w / r^2 from 1/r),
// so the minimum and both sums come from the same gathers
// (kernels/pair_interactions.hpp, pressure_gradient_terms_from_inverse).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/pressure_gradient.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {

void pressure_gradient_on(NlistHwyState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const double inv_density = 1.0 / p.density;
  walk_fluid_vectors(s, [&](int g, int l0, unsigned lanes) HWY_ATTR {
    const D d;
    const int k = 8 * g + l0;
    const M fluid = mask_of(lanes);
    const V re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2);
    V lowest = load_lanes(s.p.data() + k, n - k);
    V ax = hn::Zero(d), ay = ax, az = ax, bx = ax, by = ax, bz = ax;
    for_each_slot(s, g, l0, lanes, [&](const Slot& b) HWY_ATTR {
      const M m = hn::And(b.live, hn::Lt(b.dist2, re2));
      const V pj = gather(b, m, s.p.data());
      // As the scalar `if (P_j < Pmin)`: a NaN P_j is ignored.
      lowest = hn::IfThenElse(hn::And(m, hn::Lt(pj, lowest)), pj, lowest);
      const V inv = inverse_distance(b.dist2);
      const V q = hn::Mul(weight_from_inverse(inv, re), hn::Mul(inv, inv));
      const V qx = hn::Mul(b.dx, q), qy = hn::Mul(b.dy, q), qz = hn::Mul(b.dz, q);
      bx = add_where(m, bx, qx), by = add_where(m, by, qy), bz = add_where(m, bz, qz);
      ax = add_where(m, ax, hn::Mul(qx, pj)), ay = add_where(m, ay, hn::Mul(qy, pj)),
      az = add_where(m, az, hn::Mul(qz, pj));
    });
    const auto finish = [&](V a, V b) HWY_ATTR {
      return hn::Mul(hn::Mul(hn::Sub(a, hn::Mul(lowest, b)), hn::Set(d, inv_density)),
                     hn::Set(d, p.A3));
    };
    store_lanes(finish(ax, bx), fluid, s.ax.data() + k, n - k);
    store_lanes(finish(ay, by), fluid, s.ay.data() + k, n - k);
    store_lanes(finish(az, bz), fluid, s.az.data() + k, n - k);
  });
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy, NlistHwyState, pressure_gradient)
#endif
