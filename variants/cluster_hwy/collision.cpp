// cluster_hwy collision (ChkCol): each listed pair closer than rlim once; an approaching pair
// (f = (u_i - u_j) . d > 0) removes d f (collision_mass / r^2) from u_i and adds it to u_j (a
// fluid j: walls do not move); the removals summed in a[], then u -= them, as the textbook
// stages its new velocities. Pressure comes next and sees the same positions, so the same walk
// sums the number densities for it (density-inl.h).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy/collision.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/cluster_hwy/density-inl.h"
#include "variants/cluster_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {

void collision_on(ClusterHwyState& s) {
  ensure_cluster_list(s);
  const Params& p = s.params;
  const double mass = collision_mass(p.collision_coefficient, p.density, p.density);
  double *const ax = s.ax.data(), *const ay = s.ay.data(), *const az = s.az.data();
  for_fluid(s, [&](int k) { ax[k] = ay[k] = az[k] = 0.0; });
  start_densities(s);
  double* const density = s.fluid_density.data();
  for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const D4 d;
    const V4 re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2), rlim2 = hn::Set(d, p.rlim2),
             cm = hn::Set(d, mass), zero = hn::Zero(d);
    const V4 ui = hn::Set(d, s.u[i.k]), vi = hn::Set(d, s.v[i.k]), wi = hn::Set(d, s.w[i.k]);
    RowSums<4> sums;  // removals x, y, z; number density
    for_each_pair(s, i, fj, nf, wj, nw,
                  [&](const JPiece& j, M4 live, V4 dx, V4 dy, V4 dz, V4 dist2, V4 inv,
                      bool wall) MPS_INLINE_LAMBDA {
                    add_density(sums, 3, j, live, dist2, inv, re, re2, density);
                    M4 m = hn::And(live, hn::Lt(dist2, rlim2));
                    if (hn::AllFalse(d, m)) return;  // rare: pairs closer than rlim
                    // collision_pair lane by lane (du = u_i - u_j): f symmetric in i and j.
                    const V4 du = hn::Sub(ui, load_piece(j, s.u.data())),
                             dv = hn::Sub(vi, load_piece(j, s.v.data())),
                             dw = hn::Sub(wi, load_piece(j, s.w.data()));
                    V4 f = hn::Add(hn::Add(hn::Mul(du, dx), hn::Mul(dv, dy)), hn::Mul(dw, dz));
                    m = hn::And(m, hn::Gt(f, zero));
                    f = hn::Mul(f, hn::Div(cm, dist2));
                    const V4 tx = hn::Mul(dx, f), ty = hn::Mul(dy, f), tz = hn::Mul(dz, f);
                    sums.add(0, j.l0, m, tx), sums.add(1, j.l0, m, ty), sums.add(2, j.l0, m, tz);
                    if (wall) return;
                    add_to_piece(j, m, hn::Neg(tx), ax), add_to_piece(j, m, hn::Neg(ty), ay),
                        add_to_piece(j, m, hn::Neg(tz), az);
                  });
    ax[i.k] += sums.total(0), ay[i.k] += sums.total(1), az[i.k] += sums.total(2);
    density[i.k] += sums.total(3);
  });
  // Every pair has read the old velocities: the new ones, and a = 0 again.
  for_fluid(s, [&](int k) {
    s.u[k] -= ax[k], s.v[k] -= ay[k], s.w[k] -= az[k];
    ax[k] = ay[k] = az[k] = 0.0;
  });
  s.fluid_density_ready = true;
}

}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy, ClusterHwyState, collision)
#endif
