// cluster_hwy_mixed pressure gradient (PrsGrdTrm): cluster_hwy's one walk on float lanes,
// grad_i = (A3 / rho) (sum_j P_j g_ij - Pmin_i sum_j g_ij) with g_ij = d w / r^2 in float, the
// sums and the lowest P in double; a fluid j takes -P_i g_ij and -g_ij from the same pair, and
// P_i towards its own minimum. The pressures enter as floats everywhere, Pmin_i too.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy_mixed/pressure_gradient.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <limits>

#include "variants/cluster_hwy_mixed/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy_mixed::HWY_NAMESPACE {

void pressure_gradient_on(ClusterHwyMixedState& s) {
  cluster_hwy::ensure_cluster_list(s);
  write_floats(s, Floats::pressures);
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  for (auto* a : {&s.gx, &s.gy, &s.gz, &s.lowest}) a->resize(n);
  double *const ax = s.ax.data(), *const ay = s.ay.data(), *const az = s.az.data();
  double *const gx = s.gx.data(), *const gy = s.gy.data(), *const gz = s.gz.data();
  double* const lowest = s.lowest.data();
  const float* const prs = s.fp.data();
  fp64::for_fluid(s, [&](int k) {
    ax[k] = ay[k] = az[k] = gx[k] = gy[k] = gz[k] = 0.0;
    lowest[k] = prs[k];
  });
  fp64::for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj,
                              int nw) HWY_ATTR {
    const DF d;
    const VF re = hn::Set(d, static_cast<float>(p.re)), re2 = hn::Set(d, static_cast<float>(p.re2)),
             pi = hn::Set(d, prs[i.k]), none = hn::Set(d, std::numeric_limits<float>::infinity());
    RowSums<7> sums;  // sum P_j g (x, y, z), sum g (x, y, z), the lowest P_j seen
    sums.start(6, hn::Set(D4(), prs[i.k]));
    for_each_float_pair(
        s, i, fj, nf, wj, nw,
        [&](const Pieces& j, MF live, VF dx, VF dy, VF dz, VF dist2, VF inv, bool wall)
            MPS_INLINE_LAMBDA {
              const MF m = hn::And(live, hn::Lt(dist2, re2));
              const VF pj = load_pieces(j, prs);
              widen(j, hn::IfThenElse(m, pj, none),
                    [&](const JPiece& jp, M4 lanes, V4 v)
                        MPS_INLINE_LAMBDA { sums.lower(6, jp.l0, lanes, v); });
              const VF q = hn::Mul(weight_in(m, inv, re), hn::Mul(inv, inv));
              const VF qx = hn::Mul(dx, q), qy = hn::Mul(dy, q), qz = hn::Mul(dz, q);
              add_to_i(j, hn::Mul(qx, pj), sums, 0), add_to_i(j, hn::Mul(qy, pj), sums, 1),
                  add_to_i(j, hn::Mul(qz, pj), sums, 2);
              add_to_both(j, qx, sums, 3, gx, wall), add_to_both(j, qy, sums, 4, gy, wall),
                  add_to_both(j, qz, sums, 5, gz, wall);
              if (wall) return;
              // For j: g_ji = -g_ij.
              add_to_j(j, hn::Neg(hn::Mul(qx, pi)), ax), add_to_j(j, hn::Neg(hn::Mul(qy, pi)), ay),
                  add_to_j(j, hn::Neg(hn::Mul(qz, pi)), az);
              widen(j, hn::IfThenElse(m, pi, none),
                    [&](const JPiece& jp, M4 lanes, V4 v) MPS_INLINE_LAMBDA {
                      const V4 held = fp64::load_piece(jp, lowest);
                      fp64::store_lanes(fp64::lower(lanes, v, held), lanes, lowest + jp.k, jp.have);
                    });
            });
    ax[i.k] += sums.total(0), ay[i.k] += sums.total(1), az[i.k] += sums.total(2);
    gx[i.k] += sums.total(3), gy[i.k] += sums.total(4), gz[i.k] += sums.total(5);
    double least = lowest[i.k];
    const double* low = sums.lanes(6);
    for (int l = 0; l < fp64::kM; ++l) least = low[l] < least ? low[l] : least;
    lowest[i.k] = least;
  });
  const double scale = 1.0 / p.density;
  fp64::for_fluid(s, [&](int k) {
    ax[k] = ((ax[k] - lowest[k] * gx[k]) * scale) * p.A3;
    ay[k] = ((ay[k] - lowest[k] * gy[k]) * scale) * p.A3;
    az[k] = ((az[k] - lowest[k] * gz[k]) * scale) * p.A3;
  });
}

}  // namespace mps::cluster_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy_mixed, ClusterHwyMixedState, pressure_gradient)
#endif
