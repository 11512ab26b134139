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
  for_each_i_cluster(s, [&](int c, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const D4 d;
    const ICluster ic = i_cluster(s, c);
    if (!ic.rows) return;
    const V4 re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2);
    ISums<3> sums;
    V4 uj = hn::Zero(d), vj = uj, wj_ = uj, sx = uj, sy = uj, sz = uj;  // the piece's, its sums
    for_each_pair_row(
        s, c, ic, fj, nf, wj, nw,
        [&](const JPiece& j, bool) HWY_ATTR {
          uj = load_piece(j, s.u.data()), vj = load_piece(j, s.v.data()),
          wj_ = load_piece(j, s.w.data());
          sx = sy = sz = hn::Zero(d);
        },
        [&](const JPiece& j, int r, M4 live, V4, V4, V4, V4 dist2, V4 inv, bool) HWY_ATTR {
          const M4 m = hn::And(live, hn::Lt(dist2, re2));
          const int k = ic.first + r;
          const V4 w = weight_from_inverse(inv, re);
          const V4 tx = hn::Mul(hn::Sub(uj, hn::Set(d, s.u[k])), w),
                   ty = hn::Mul(hn::Sub(vj, hn::Set(d, s.v[k])), w),
                   tz = hn::Mul(hn::Sub(wj_, hn::Set(d, s.w[k])), w);
          sums.add(0, r, j.l0, m, tx), sums.add(1, r, j.l0, m, ty), sums.add(2, r, j.l0, m, tz);
          sx = hn::IfThenElse(m, hn::Sub(sx, tx), sx), sy = hn::IfThenElse(m, hn::Sub(sy, ty), sy),
          sz = hn::IfThenElse(m, hn::Sub(sz, tz), sz);
        },
        [&](const JPiece& j, bool wall) HWY_ATTR {
          if (wall) return;
          add_to_piece(j, sx, ax), add_to_piece(j, sy, ay), add_to_piece(j, sz, az);
        });
    for (unsigned rows = ic.rows; rows; rows &= rows - 1) {
      const int r = __builtin_ctz(rows), k = ic.first + r;
      ax[k] += sums.total(0, r), ay[k] += sums.total(1, r), az[k] += sums.total(2, r);
    }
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
