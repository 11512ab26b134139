// nlist_hwy_mixed pressure gradient (PrsGrdTrm) in one walk of the padded lists, two slots a
// step on float lanes, positions and P read as (x, y) and (z, P) pairs (2 gathers per slot
// instead of 4 on AVX2 and AVX-512). nlist_avx512_mixed's form: with P_j - P_i in place of P_j,
// sum (P_j - Pmin) d q = a + (P_i - Pmin) b, a = sum (P_j - P_i) d q, b = sum d q, the same sum
// with far less cancellation in float; the finish in double.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy_mixed/pressure_gradient.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy_mixed/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy_mixed::HWY_NAMESPACE {

void pressure_gradient_on(NlistHwyMixedState& s) {
  nlist_hwy::ensure_list(s);
  ensure_pairs(s, false);
  // (z, P) from the pressures of now.
#pragma omp parallel for schedule(static)
  for (int k = 0; k < s.live; ++k)
    s.zp[2 * k] = s.zw[2 * k], s.zp[2 * k + 1] = static_cast<float>(s.p[k]);
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const double scale = 1.0 / p.density * p.A3;
  fp64::walk_fluid_vectors(s, [&](int g, int l0, unsigned lanes) HWY_ATTR {
    const DF d;
    const int k = 8 * g + l0;
    const VF re = hn::Set(d, static_cast<float>(p.re)), re2 = hn::Set(d, static_cast<float>(p.re2));
    const VF pi = own_second(s.zp.data(), k);
    VF lowest = pi;
    VF ax = hn::Zero(d), ay = ax, az = ax, bx = ax, by = ax, bz = ax;
    for_each_slot_pair(s, g, l0, lanes, s.zp.data(), [&](const Slots& b) HWY_ATTR {
      const MF m = hn::And(b.live, hn::Lt(b.dist2, re2));
      const VF pj = b.second;
      // As the scalar `if (P_j < Pmin)`: a NaN P_j is ignored.
      lowest = hn::IfThenElse(hn::And(m, hn::Lt(pj, lowest)), pj, lowest);
      const VF inv = inverse_distance(b.dist2);
      const VF q = hn::Mul(weight_from_inverse(m, inv, re), hn::Mul(inv, inv));
      const VF qx = hn::Mul(b.dx, q), qy = hn::Mul(b.dy, q), qz = hn::Mul(b.dz, q);
      bx = add_where(m, bx, qx), by = add_where(m, by, qy), bz = add_where(m, bz, qz);
      const VF dp = hn::Sub(pj, pi);
      ax = add_where(m, ax, hn::Mul(qx, dp)), ay = add_where(m, ay, hn::Mul(qy, dp)),
      az = add_where(m, az, hn::Mul(qz, dp));
    });
    const V spread = hn::Sub(lower_to_double(pi), hn::PromoteTo(D(), fold_min(lowest)));
    const auto finish = [&](VF a, VF b) HWY_ATTR {
      return hn::Mul(hn::Add(fold_to_double(a), hn::Mul(spread, fold_to_double(b))),
                     hn::Set(D(), scale));
    };
    const M fluid = fp64::mask_of(lanes);
    fp64::store_lanes(finish(ax, bx), fluid, s.ax.data() + k, n - k);
    fp64::store_lanes(finish(ay, by), fluid, s.ay.data() + k, n - k);
    fp64::store_lanes(finish(az, bz), fluid, s.az.data() + k, n - k);
  });
}

}  // namespace mps::nlist_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy_mixed, NlistHwyMixedState, pressure_gradient)
#endif
