// cluster_hwy_mixed collision (ChkCol): cluster_hwy's on float lanes, each listed pair closer
// than rlim once; an approaching pair removes d f (collision_mass / r^2) from u_i and adds it to
// u_j (a fluid j); the removals summed in double in a[], then u -= them. The same walk sums the
// number densities for pressure.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy_mixed/collision.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/cluster_hwy_mixed/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy_mixed::HWY_NAMESPACE {

void collision_on(ClusterHwyMixedState& s) {
  cluster_hwy::ensure_cluster_list(s);
  write_floats(s, Floats::velocities);
  const Params& p = s.params;
  const float mass =
      static_cast<float>(collision_mass(p.collision_coefficient, p.density, p.density));
  double *const ax = s.ax.data(), *const ay = s.ay.data(), *const az = s.az.data();
  fp64::for_fluid(s, [&](int k) { ax[k] = ay[k] = az[k] = 0.0; });
  fp64::start_densities(s);
  double* const density = s.fluid_density.data();
  fp64::for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj,
                              int nw) HWY_ATTR {
    const DF d;
    const VF re = hn::Set(d, static_cast<float>(p.re)), re2 = hn::Set(d, static_cast<float>(p.re2)),
             rlim2 = hn::Set(d, static_cast<float>(p.rlim2)), cm = hn::Set(d, mass),
             zero = hn::Zero(d);
    const VF ui = hn::Set(d, s.fu[i.k]), vi = hn::Set(d, s.fv[i.k]), wi = hn::Set(d, s.fw[i.k]);
    RowSums<4> sums;  // removals x, y, z; number density
    for_each_float_pair(
        s, i, fj, nf, wj, nw,
        [&](const Pieces& j, MF live, VF dx, VF dy, VF dz, VF dist2, VF inv, bool wall)
            MPS_INLINE_LAMBDA {
              add_density(j, live, dist2, inv, re, re2, sums, 3, density);
              MF m = hn::And(live, hn::Lt(dist2, rlim2));
              if (hn::AllFalse(d, m)) return;  // rare: pairs closer than rlim
              // collision_pair lane by lane (du = u_i - u_j): f symmetric in i and j.
              const VF du = hn::Sub(ui, load_pieces(j, s.fu.data())),
                       dv = hn::Sub(vi, load_pieces(j, s.fv.data())),
                       dw = hn::Sub(wi, load_pieces(j, s.fw.data()));
              VF f = hn::Add(hn::Add(hn::Mul(du, dx), hn::Mul(dv, dy)), hn::Mul(dw, dz));
              m = hn::And(m, hn::Gt(f, zero));
              f = hn::IfThenElseZero(m, hn::Mul(f, hn::Div(cm, dist2)));
              add_to_both(j, hn::Mul(dx, f), sums, 0, ax, wall),
                  add_to_both(j, hn::Mul(dy, f), sums, 1, ay, wall),
                  add_to_both(j, hn::Mul(dz, f), sums, 2, az, wall);
            });
    ax[i.k] += sums.total(0), ay[i.k] += sums.total(1), az[i.k] += sums.total(2);
    density[i.k] += sums.total(3);
  });
  // Every pair has read the old velocities: the new ones, and a = 0 again.
  fp64::for_fluid(s, [&](int k) {
    s.u[k] -= ax[k], s.v[k] -= ay[k], s.w[k] -= az[k];
    ax[k] = ay[k] = az[k] = 0.0;
  });
  s.fluid_density_ready = true;
}

}  // namespace mps::cluster_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy_mixed, ClusterHwyMixedState, collision)
#endif
