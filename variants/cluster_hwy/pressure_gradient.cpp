// cluster_hwy pressure gradient (PrsGrdTrm) in one walk, each listed pair within re once:
// grad_i = (A3 / rho) (sum_j P_j g_ij - Pmin_i sum_j g_ij) with g_ij = d w / r^2 (from 1/r), so
// Pmin_i, known only after every pair of i, enters once at the end; g_ji = -g_ij, so a fluid j
// takes -P_i g_ij and -g_ij from the same pair, and P_i towards its own minimum.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy/pressure_gradient.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <limits>

#include "variants/cluster_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {

using nlist_hwy::HWY_NAMESPACE::weight_from_inverse;

namespace {

// As the scalar `if (P < Pmin) Pmin = P`: a NaN P is ignored.
HWY_INLINE V4 lower(M4 m, V4 p, V4 lowest) {
  return hn::IfThenElse(hn::And(m, hn::Lt(p, lowest)), p, lowest);
}

}  // namespace

void pressure_gradient_on(ClusterHwyState& s) {
  ensure_cluster_list(s);
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  for (auto* a : {&s.gx, &s.gy, &s.gz, &s.lowest}) a->resize(n);
  double *const ax = s.ax.data(), *const ay = s.ay.data(), *const az = s.az.data();
  double *const gx = s.gx.data(), *const gy = s.gy.data(), *const gz = s.gz.data();
  double* const lowest = s.lowest.data();
  const double* const prs = s.p.data();
  for_fluid(s, [&](int k) {
    ax[k] = ay[k] = az[k] = gx[k] = gy[k] = gz[k] = 0.0;
    lowest[k] = prs[k];
  });
  for_each_i_cluster(s, [&](int c, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const D4 d;
    const ICluster ic = i_cluster(s, c);
    if (!ic.rows) return;
    const V4 re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2), zero = hn::Zero(d),
             infinity = hn::Set(d, std::numeric_limits<double>::infinity());
    ISums<6> sums;                  // sum P_j g (x, y, z), sum g (x, y, z)
    HWY_ALIGN double low[kM * kM];  // each row's lowest P seen, per j lane
    for (int r = 0; r < kM; ++r)
      for (int l = 0; l < kM; ++l) low[kM * r + l] = r < ic.count ? prs[ic.first + r] : 0.0;
    V4 pj = zero, ax_j = zero, ay_j = zero, az_j = zero, gx_j = zero, gy_j = zero, gz_j = zero,
       low_j = infinity;
    for_each_pair_row(
        s, c, ic, fj, nf, wj, nw,
        [&](const JPiece& j, bool) HWY_ATTR {
          pj = load_piece(j, prs);
          ax_j = ay_j = az_j = gx_j = gy_j = gz_j = zero;
          low_j = infinity;
        },
        [&](const JPiece& j, int r, M4 live, V4 dx, V4 dy, V4 dz, V4 dist2, V4 inv, bool) HWY_ATTR {
          const M4 m = hn::And(live, hn::Lt(dist2, re2));
          const V4 pi = hn::Set(d, prs[ic.first + r]);
          double* const row_low = low + kM * r + j.l0;
          hn::Store(lower(m, pj, hn::Load(d, row_low)), d, row_low);
          low_j = lower(m, pi, low_j);
          const V4 q = hn::Mul(weight_from_inverse(inv, re), hn::Mul(inv, inv));
          const V4 qx = hn::Mul(dx, q), qy = hn::Mul(dy, q), qz = hn::Mul(dz, q);
          sums.add(0, r, j.l0, m, hn::Mul(qx, pj)), sums.add(1, r, j.l0, m, hn::Mul(qy, pj)),
              sums.add(2, r, j.l0, m, hn::Mul(qz, pj));
          sums.add(3, r, j.l0, m, qx), sums.add(4, r, j.l0, m, qy), sums.add(5, r, j.l0, m, qz);
          // For j: g_ji = -g_ij.
          ax_j = hn::IfThenElse(m, hn::Sub(ax_j, hn::Mul(qx, pi)), ax_j);
          ay_j = hn::IfThenElse(m, hn::Sub(ay_j, hn::Mul(qy, pi)), ay_j);
          az_j = hn::IfThenElse(m, hn::Sub(az_j, hn::Mul(qz, pi)), az_j);
          gx_j = hn::IfThenElse(m, hn::Sub(gx_j, qx), gx_j);
          gy_j = hn::IfThenElse(m, hn::Sub(gy_j, qy), gy_j);
          gz_j = hn::IfThenElse(m, hn::Sub(gz_j, qz), gz_j);
        },
        [&](const JPiece& j, bool wall) HWY_ATTR {
          if (wall) return;
          add_to_piece(j, ax_j, ax), add_to_piece(j, ay_j, ay), add_to_piece(j, az_j, az);
          add_to_piece(j, gx_j, gx), add_to_piece(j, gy_j, gy), add_to_piece(j, gz_j, gz);
          const V4 held = load_piece(j, lowest);
          const M4 mine = mask_of<D4>(j.lanes);
          store_lanes(hn::IfThenElse(hn::Lt(low_j, held), low_j, held), mine, lowest + j.k, j.have);
        });
    for (unsigned rows = ic.rows; rows; rows &= rows - 1) {
      const int r = __builtin_ctz(rows), k = ic.first + r;
      ax[k] += sums.total(0, r), ay[k] += sums.total(1, r), az[k] += sums.total(2, r);
      gx[k] += sums.total(3, r), gy[k] += sums.total(4, r), gz[k] += sums.total(5, r);
      double least = lowest[k];
      for (int l = 0; l < kM; ++l) least = low[kM * r + l] < least ? low[kM * r + l] : least;
      lowest[k] = least;
    }
  });
  const double scale = 1.0 / p.density;
  for_fluid(s, [&](int k) {
    ax[k] = ((ax[k] - lowest[k] * gx[k]) * scale) * p.A3;
    ay[k] = ((ay[k] - lowest[k] * gy[k]) * scale) * p.A3;
    az[k] = ((az[k] - lowest[k] * gz[k]) * scale) * p.A3;
  });
}

}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy, ClusterHwyState, pressure_gradient)
#endif
