// cluster_hwy_mixed pressure gradient (PrsGrdTrm): cluster_hwy's two walks on float lanes, each
// pair within re once: Pmin_i first, then grad_i = (A3 / rho) sum_j (P_j - Pmin_i) g_ij with
// g_ij = d w / r^2 and the difference in float, the sums in double; a fluid j takes
// -(P_i - Pmin_j) g_ij from the same pair. The pressures enter as floats, Pmin too.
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
  s.lowest.resize(s.size());
  double *const ax = s.ax.data(), *const ay = s.ay.data(), *const az = s.az.data();
  double* const lowest = s.lowest.data();
  const float* const prs = s.fp.data();
  fp64::for_fluid(s, [&](int k) {
    ax[k] = ay[k] = az[k] = 0.0;
    lowest[k] = prs[k];
  });
  const float none = std::numeric_limits<float>::infinity();
  // Pmin_i: each pair within re once, P_j towards i's minimum and P_i towards a fluid j's.
  fp64::for_each_i_row(
      s, [&](const IRow& i, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
        const DF d;
        const VF re2 = hn::Set(d, static_cast<float>(p.re2)), pi = hn::Set(d, prs[i.k]);
        RowSums<1> low;
        low.start(0, hn::Set(D4(), prs[i.k]));
        for_each_float_pair<false>(
            s, i, fj, nf, wj, nw,
            [&](const Pieces& j, MF live, VF, VF, VF, VF dist2, VF, bool wall) MPS_INLINE_LAMBDA {
              const MF m = hn::And(live, hn::Lt(dist2, re2));
              widen(j, hn::IfThenElse(m, load_pieces(j, prs), hn::Set(d, none)),
                    [&](const JPiece& jp, M4 lanes, V4 v)
                        MPS_INLINE_LAMBDA { low.lower(0, jp.l0, lanes, v); });
              if (wall) return;
              widen(j, hn::IfThenElse(m, pi, hn::Set(d, none)),
                    [&](const JPiece& jp, M4 lanes, V4 v) MPS_INLINE_LAMBDA {
                      const V4 held = fp64::load_piece(jp, lowest);
                      fp64::store_lanes(fp64::lower(lanes, v, held), lanes, lowest + jp.k, jp.have);
                    });
            });
        double least = lowest[i.k];
        const double* l = low.lanes(0);
        for (int q = 0; q < fp64::kM; ++q) least = l[q] < least ? l[q] : least;
        lowest[i.k] = least;
      });
  // The lowest pressures as floats (they are float pressures), for the sums' differences.
  float* const fmin = s.fmin.data();
  fp64::for_fluid(s, [&](int k) { fmin[k] = static_cast<float>(lowest[k]); });
  // The sums, each pair within re once: i takes (P_j - Pmin_i) g_ij, a fluid j
  // (P_i - Pmin_j) g_ji = -(P_i - Pmin_j) g_ij.
  fp64::for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj,
                              int nw) HWY_ATTR {
    const DF d;
    const VF re = hn::Set(d, static_cast<float>(p.re)), re2 = hn::Set(d, static_cast<float>(p.re2)),
             pi = hn::Set(d, prs[i.k]), least = hn::Set(d, fmin[i.k]);
    RowSums<3> sums;
    for_each_float_pair(
        s, i, fj, nf, wj, nw,
        [&](const Pieces& j, MF live, VF dx, VF dy, VF dz, VF dist2, VF inv, bool wall)
            MPS_INLINE_LAMBDA {
              const MF m = hn::And(live, hn::Lt(dist2, re2));
              const VF q = hn::Mul(weight_in(m, inv, re), hn::Mul(inv, inv));
              const VF qi = hn::Mul(hn::Sub(load_pieces(j, prs), least), q);
              add_to_i(j, hn::Mul(dx, qi), sums, 0), add_to_i(j, hn::Mul(dy, qi), sums, 1),
                  add_to_i(j, hn::Mul(dz, qi), sums, 2);
              if (wall) return;
              const VF qj = hn::Mul(hn::Sub(pi, load_pieces(j, fmin)), q);
              add_to_j(j, hn::Neg(hn::Mul(dx, qj)), ax), add_to_j(j, hn::Neg(hn::Mul(dy, qj)), ay),
                  add_to_j(j, hn::Neg(hn::Mul(dz, qj)), az);
            });
    ax[i.k] += sums.total(0), ay[i.k] += sums.total(1), az[i.k] += sums.total(2);
  });
  const double scale = 1.0 / p.density;
  fp64::for_fluid(s, [&](int k) {
    ax[k] = (ax[k] * scale) * p.A3, ay[k] = (ay[k] * scale) * p.A3;
    az[k] = (az[k] * scale) * p.A3;
  });
}

}  // namespace mps::cluster_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy_mixed, ClusterHwyMixedState, pressure_gradient)
#endif
