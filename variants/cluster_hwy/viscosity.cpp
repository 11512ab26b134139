// cluster_hwy viscosity (VscTrm): each listed pair once, t = (u_j - u_i) w(r) from 1/r added to
// i and subtracted from j (a fluid j: walls do not move); a = A1 sum.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy/viscosity.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/cluster_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {

using nlist_hwy::HWY_NAMESPACE::weight_from_inverse;

void viscosity_on(ClusterHwyState& s) {
  ensure_cluster_list(s);
  const Params& p = s.params;
  double *const ax = s.ax.data(), *const ay = s.ay.data(), *const az = s.az.data();
  for_fluid(s, [&](int k) { ax[k] = ay[k] = az[k] = 0.0; });
  for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const D4 d;
    const V4 re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2);
    const V4 ui = hn::Set(d, s.u[i.k]), vi = hn::Set(d, s.v[i.k]), wi = hn::Set(d, s.w[i.k]);
    RowSums<3> sums;
    for_each_pair(
        s, i, fj, nf, wj, nw,
        [&](const JPiece& j, M4 live, V4, V4, V4, V4 dist2, V4 inv, bool wall) MPS_INLINE_LAMBDA {
          const M4 m = hn::And(live, hn::Lt(dist2, re2));
          const V4 w = weight_from_inverse(inv, re);
          const V4 tx = hn::Mul(hn::Sub(load_piece(j, s.u.data()), ui), w),
                   ty = hn::Mul(hn::Sub(load_piece(j, s.v.data()), vi), w),
                   tz = hn::Mul(hn::Sub(load_piece(j, s.w.data()), wi), w);
          sums.add(0, j.l0, m, tx), sums.add(1, j.l0, m, ty), sums.add(2, j.l0, m, tz);
          if (wall) return;
          add_to_piece(j, m, hn::Neg(tx), ax), add_to_piece(j, m, hn::Neg(ty), ay),
              add_to_piece(j, m, hn::Neg(tz), az);
        });
    ax[i.k] += sums.total(0), ay[i.k] += sums.total(1), az[i.k] += sums.total(2);
  });
  const double a1 = p.A1;
  for_fluid(s, [&](int k) { ax[k] *= a1, ay[k] *= a1, az[k] *= a1; });
}

}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy, ClusterHwyState, viscosity)
#endif
