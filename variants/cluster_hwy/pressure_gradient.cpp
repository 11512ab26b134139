// cluster_hwy pressure gradient (PrsGrdTrm) in two walks, each listed pair within re once:
// Pmin_i first (P_j towards i's minimum, P_i towards a fluid j's), then
// grad_i = (A3 / rho) sum_j (P_j - Pmin_i) g_ij with g_ij = d w / r^2 (from 1/r); g_ji = -g_ij,
// so a fluid j takes -(P_i - Pmin_j) g_ij from the same pair. (One walk summing P_j g_ij and
// g_ij apart, Pmin entering at the end, had 7 sums on each side of a pair: slower.)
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
  s.lowest.resize(s.size());
  double *const ax = s.ax.data(), *const ay = s.ay.data(), *const az = s.az.data();
  double* const lowest = s.lowest.data();
  const double* const prs = s.p.data();
  for_fluid(s, [&](int k) {
    ax[k] = ay[k] = az[k] = 0.0;
    lowest[k] = prs[k];
  });
  // Pmin_i: each pair within re once, P_j towards i's minimum and P_i towards a fluid j's.
  for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const D4 d;
    const V4 re2 = hn::Set(d, p.re2), pi = hn::Set(d, prs[i.k]);
    RowSums<1> low;
    low.start(0, pi);
    for_each_pair<false>(
        s, i, fj, nf, wj, nw,
        [&](const JPiece& j, M4 live, V4, V4, V4, V4 dist2, V4, bool wall) MPS_INLINE_LAMBDA {
          const M4 m = hn::And(live, hn::Lt(dist2, re2));
          low.lower(0, j.l0, m, load_piece(j, prs));
          if (wall) return;
          const V4 held = load_piece(j, lowest);
          store_lanes(lower(m, pi, held), mask_of<D4>(j.lanes), lowest + j.k, j.have);
        });
    double least = lowest[i.k];
    const double* l = low.lanes(0);
    for (int q = 0; q < kM; ++q) least = l[q] < least ? l[q] : least;
    lowest[i.k] = least;
  });
  // The sums, each pair within re once: i takes (P_j - Pmin_i) g_ij, a fluid j
  // (P_i - Pmin_j) g_ji = -(P_i - Pmin_j) g_ij.
  for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const D4 d;
    const V4 re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2), pi = hn::Set(d, prs[i.k]),
             least = hn::Set(d, lowest[i.k]);
    RowSums<3> sums;
    for_each_pair(s, i, fj, nf, wj, nw,
                  [&](const JPiece& j, M4 live, V4 dx, V4 dy, V4 dz, V4 dist2, V4 inv, bool wall)
                      MPS_INLINE_LAMBDA {
                        const M4 m = hn::And(live, hn::Lt(dist2, re2));
                        const V4 q = hn::Mul(weight_from_inverse(inv, re), hn::Mul(inv, inv));
                        const V4 qi = hn::Mul(hn::Sub(load_piece(j, prs), least), q);
                        sums.add(0, j.l0, m, hn::Mul(dx, qi)),
                            sums.add(1, j.l0, m, hn::Mul(dy, qi)),
                            sums.add(2, j.l0, m, hn::Mul(dz, qi));
                        if (wall) return;
                        const V4 qj = hn::Mul(hn::Sub(pi, load_piece(j, lowest)), q);
                        add_to_piece(j, m, hn::Neg(hn::Mul(dx, qj)), ax);
                        add_to_piece(j, m, hn::Neg(hn::Mul(dy, qj)), ay);
                        add_to_piece(j, m, hn::Neg(hn::Mul(dz, qj)), az);
                      });
    ax[i.k] += sums.total(0), ay[i.k] += sums.total(1), az[i.k] += sums.total(2);
  });
  const double scale = 1.0 / p.density;
  for_fluid(s, [&](int k) {
    ax[k] = (ax[k] * scale) * p.A3, ay[k] = (ay[k] * scale) * p.A3;
    az[k] = (az[k] * scale) * p.A3;
  });
}

}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy, ClusterHwyState, pressure_gradient)
#endif
