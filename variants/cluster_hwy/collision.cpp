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
  for_each_i_cluster(s, [&](int c, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const D4 d;
    const ICluster ic = i_cluster(s, c);
    if (!ic.rows) return;
    const V4 re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2), rlim2 = hn::Set(d, p.rlim2),
             cm = hn::Set(d, mass), zero = hn::Zero(d);
    ISums<4> sums;  // removals x, y, z; number density
    V4 uj = zero, vj = zero, wj_ = zero, rx = zero, ry = zero, rz = zero, nj = zero;
    for_each_pair_row(
        s, c, ic, fj, nf, wj, nw,
        [&](const JPiece& j, bool) HWY_ATTR {
          uj = load_piece(j, s.u.data()), vj = load_piece(j, s.v.data()),
          wj_ = load_piece(j, s.w.data());
          rx = ry = rz = nj = zero;
        },
        [&](const JPiece& j, int r, M4 live, V4 dx, V4 dy, V4 dz, V4 dist2, V4 inv, bool) HWY_ATTR {
          add_density(sums, 3, j, r, live, dist2, inv, re, re2, nj);
          M4 m = hn::And(live, hn::Lt(dist2, rlim2));
          if (hn::AllFalse(d, m)) return;
          // collision_pair lane by lane (du = u_i - u_j): f symmetric in i and j.
          const int k = ic.first + r;
          const V4 du = hn::Sub(hn::Set(d, s.u[k]), uj), dv = hn::Sub(hn::Set(d, s.v[k]), vj),
                   dw = hn::Sub(hn::Set(d, s.w[k]), wj_);
          V4 f = hn::Add(hn::Add(hn::Mul(du, dx), hn::Mul(dv, dy)), hn::Mul(dw, dz));
          m = hn::And(m, hn::Gt(f, zero));
          if (hn::AllFalse(d, m)) return;
          f = hn::Mul(f, hn::Div(cm, dist2));
          const V4 tx = hn::Mul(dx, f), ty = hn::Mul(dy, f), tz = hn::Mul(dz, f);
          sums.add(0, r, j.l0, m, tx), sums.add(1, r, j.l0, m, ty), sums.add(2, r, j.l0, m, tz);
          rx = hn::IfThenElse(m, hn::Sub(rx, tx), rx), ry = hn::IfThenElse(m, hn::Sub(ry, ty), ry),
          rz = hn::IfThenElse(m, hn::Sub(rz, tz), rz);
        },
        [&](const JPiece& j, bool wall) HWY_ATTR {
          add_to_piece(j, nj, density);
          if (wall) return;
          add_to_piece(j, rx, ax), add_to_piece(j, ry, ay), add_to_piece(j, rz, az);
        });
    for (unsigned rows = ic.rows; rows; rows &= rows - 1) {
      const int r = __builtin_ctz(rows), k = ic.first + r;
      ax[k] += sums.total(0, r), ay[k] += sums.total(1, r), az[k] += sums.total(2, r);
      density[k] += sums.total(3, r);
    }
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
