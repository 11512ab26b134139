// cluster_hwy pressure gradient (PrsGrdTrm) in one walk, each listed pair within re once:
// grad_i = (A3 / rho) (sum_j P_j g_ij - Pmin_i sum_j g_ij) with g_ij = d w / r^2 (from 1/r), so
// Pmin_i, known only after every pair of i, enters once at the end; g_ji = -g_ij, so a fluid j
// takes -P_i g_ij and -g_ij from the same pair, and P_i towards its own minimum.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy/pressure_gradient.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/cluster_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {

using nlist_hwy::HWY_NAMESPACE::weight_from_inverse;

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
  for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const D4 d;
    const V4 re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2), pi = hn::Set(d, prs[i.k]);
    RowSums<7> sums;  // sum P_j g (x, y, z), sum g (x, y, z), the lowest P_j seen
    sums.start(6, pi);
    for_each_pair(s, i, fj, nf, wj, nw,
                  [&](const JPiece& j, M4 live, V4 dx, V4 dy, V4 dz, V4 dist2, V4 inv,
                      bool wall) MPS_INLINE_LAMBDA {
                    const M4 m = hn::And(live, hn::Lt(dist2, re2));
                    const V4 pj = load_piece(j, prs);
                    sums.lower(6, j.l0, m, pj);
                    const V4 q = hn::Mul(weight_from_inverse(inv, re), hn::Mul(inv, inv));
                    const V4 qx = hn::Mul(dx, q), qy = hn::Mul(dy, q), qz = hn::Mul(dz, q);
                    sums.add(0, j.l0, m, hn::Mul(qx, pj)), sums.add(1, j.l0, m, hn::Mul(qy, pj)),
                        sums.add(2, j.l0, m, hn::Mul(qz, pj));
                    sums.add(3, j.l0, m, qx), sums.add(4, j.l0, m, qy), sums.add(5, j.l0, m, qz);
                    if (wall) return;
                    // For j: g_ji = -g_ij.
                    add_to_piece(j, m, hn::Neg(hn::Mul(qx, pi)), ax);
                    add_to_piece(j, m, hn::Neg(hn::Mul(qy, pi)), ay);
                    add_to_piece(j, m, hn::Neg(hn::Mul(qz, pi)), az);
                    add_to_piece(j, m, hn::Neg(qx), gx), add_to_piece(j, m, hn::Neg(qy), gy),
                        add_to_piece(j, m, hn::Neg(qz), gz);
                    const V4 held = load_piece(j, lowest);
                    store_lanes(lower(m, pi, held), mask_of<D4>(j.lanes), lowest + j.k, j.have);
                  });
    ax[i.k] += sums.total(0), ay[i.k] += sums.total(1), az[i.k] += sums.total(2);
    gx[i.k] += sums.total(3), gy[i.k] += sums.total(4), gz[i.k] += sums.total(5);
    double least = lowest[i.k];
    const double* low = sums.lanes(6);
    for (int l = 0; l < kM; ++l) least = low[l] < least ? low[l] : least;
    lowest[i.k] = least;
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
