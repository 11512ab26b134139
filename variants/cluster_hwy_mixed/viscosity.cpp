// cluster_hwy_mixed viscosity (VscTrm): cluster_hwy's on float lanes, each listed pair once,
// t = (u_j - u_i) w(r) widened to double, added to i and subtracted from j (a fluid j: walls do
// not move); a = A1 sum.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy_mixed/viscosity.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/cluster_hwy_mixed/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy_mixed::HWY_NAMESPACE {

void viscosity_on(ClusterHwyMixedState& s) {
  cluster_hwy::ensure_cluster_list(s);
  write_floats(s, Floats::velocities);
  const Params& p = s.params;
  double *const ax = s.ax.data(), *const ay = s.ay.data(), *const az = s.az.data();
  fp64::for_fluid(s, [&](int k) { ax[k] = ay[k] = az[k] = 0.0; });
  fp64::for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj,
                              int nw) HWY_ATTR {
    const DF d;
    const VF re = hn::Set(d, static_cast<float>(p.re)), re2 = hn::Set(d, static_cast<float>(p.re2));
    const VF ui = hn::Set(d, s.fu[i.k]), vi = hn::Set(d, s.fv[i.k]), wi = hn::Set(d, s.fw[i.k]);
    RowSums<3> sums;
    for_each_float_pair(
        s, i, fj, nf, wj, nw,
        [&](const Pieces& j, MF live, VF, VF, VF, VF dist2, VF inv, bool wall) MPS_INLINE_LAMBDA {
          const VF w = weight_in(hn::And(live, hn::Lt(dist2, re2)), inv, re);
          const VF tx = hn::Mul(hn::Sub(load_pieces(j, s.fu.data()), ui), w),
                   ty = hn::Mul(hn::Sub(load_pieces(j, s.fv.data()), vi), w),
                   tz = hn::Mul(hn::Sub(load_pieces(j, s.fw.data()), wi), w);
          add_to_both(j, tx, sums, 0, ax, wall), add_to_both(j, ty, sums, 1, ay, wall),
              add_to_both(j, tz, sums, 2, az, wall);
        });
    ax[i.k] += sums.total(0), ay[i.k] += sums.total(1), az[i.k] += sums.total(2);
  });
  const double a1 = p.A1;
  fp64::for_fluid(s, [&](int k) { ax[k] *= a1, ay[k] *= a1, az[k] *= a1; });
}

}  // namespace mps::cluster_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy_mixed, ClusterHwyMixedState, viscosity)
#endif
