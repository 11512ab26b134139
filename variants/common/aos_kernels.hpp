// The textbook kernels on the AoS state, one particle at a time: aos_serial runs them in
// plain loops, aos_omp in OpenMP loops, so the two differ only by the loop around them.
#pragma once

#include <algorithm>

#include "kernels/dry_walls.hpp"
#include "variants/common/aos_state.hpp"

namespace mps::aos {

// Bucket build (textbook MkBkt): append each non-ghost particle to its bucket's list.
// Serial by nature (the lists are built in particle order).
inline void build_buckets(AosState& s) {
  std::fill(s.bucket_first.begin(), s.bucket_first.end(), -1);
  std::fill(s.bucket_last.begin(), s.bucket_last.end(), -1);
  std::fill(s.next.begin(), s.next.end(), -1);
  const int n = static_cast<int>(s.p.size());
  const double* pos = s.p.pos.data();
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) continue;
    const int ib = bucket_of(s.params, pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    const int last = s.bucket_last[ib];
    s.bucket_last[ib] = i;
    if (last == -1)
      s.bucket_first[ib] = i;
    else
      s.next[last] = i;
  }
}

// Viscosity (VscTrm), fluid i: a_i = A1 sum (u_j - u_i) w. The textbook adds gravity here;
// update1 adds it instead (the same arithmetic, (a + g) dt), so a scene without viscosity
// skips this kernel entirely.
inline void viscosity_of(AosState& s, int i) {
  const Params& p = s.params;
  const double* pos = s.p.pos.data();
  const double* vel = s.p.vel.data();
  const int* type = s.p.type.data();
  const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
  const double uxi = vel[3 * i], uyi = vel[3 * i + 1], uzi = vel[3 * i + 2];
  double sx = 0.0, sy = 0.0, sz = 0.0;
  for_each_candidate(s, xi, yi, zi, [&](int j) {
    const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
    const double dist2 = separation2(dx, dy, dz, p.min_dist2);
    if (in_range(dist2, p.re2) && j != i && type[j] != kGhost)
      viscosity_pair(dist2, p.re, vel[3 * j] - uxi, vel[3 * j + 1] - uyi, vel[3 * j + 2] - uzi, sx,
                     sy, sz);
  });
  double* acc = s.p.acc.data();
  acc[3 * i] = sx * p.A1;
  acc[3 * i + 1] = sy * p.A1;
  acc[3 * i + 2] = sz * p.A1;
}

// Provisional update (UpPcl1), fluid i: u += (a + g) dt; x += u dt; a = 0; out-of-domain check.
inline void update1_of(AosState& s, int i) {
  const double dt = s.params.dt;
  const double* g = s.params.gravity.data();
  double* pos = s.p.pos.data();
  double* vel = s.p.vel.data();
  double* acc = s.p.acc.data();
  for (int k = 0; k < 3; ++k) vel[3 * i + k] += (acc[3 * i + k] + g[k]) * dt;
  for (int k = 0; k < 3; ++k) pos[3 * i + k] += vel[3 * i + k] * dt;
  for (int k = 0; k < 3; ++k) acc[3 * i + k] = 0.0;
  make_ghost_if_outside(s, i);
}

// Collision (ChkCol), fluid i, Jacobi style: the new velocity is staged in acc, as the
// textbook does, and committed by collision_commit once every particle is done.
inline void collision_of(AosState& s, int i) {
  const Params& p = s.params;
  const double* pos = s.p.pos.data();
  const double* vel = s.p.vel.data();
  const int* type = s.p.type.data();
  // Fluid and wall share one density, so m_j / (m_i + m_j) is the same for every pair.
  const double mass = collision_mass(p.collision_coefficient, p.density, p.density);
  const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
  const double uxi = vel[3 * i], uyi = vel[3 * i + 1], uzi = vel[3 * i + 2];
  double vx = uxi, vy = uyi, vz = uzi;
  for_each_candidate(s, xi, yi, zi, [&](int j) {
    const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
    const double dist2 = separation2(dx, dy, dz, p.min_dist2);
    if (in_range(dist2, p.rlim2) && j != i && type[j] != kGhost)
      collision_pair(dx, dy, dz, dist2, uxi - vel[3 * j], uyi - vel[3 * j + 1],
                     uzi - vel[3 * j + 2], mass, vx, vy, vz);
  });
  double* acc = s.p.acc.data();
  acc[3 * i] = vx;
  acc[3 * i + 1] = vy;
  acc[3 * i + 2] = vz;
}

inline void collision_commit(AosState& s, int i) {
  for (int k = 0; k < 3; ++k) s.p.vel[3 * i + k] = s.p.acc[3 * i + k];
}

// Pressure (MkPrs), non-ghost i: number density, then P = rho A2 (n - n0) if n > n0.
inline void pressure_of(AosState& s, int i) {
  const Params& p = s.params;
  const double* pos = s.p.pos.data();
  const int* type = s.p.type.data();
  const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
  double ni = 0.0;
  for_each_candidate(s, xi, yi, zi, [&](int j) {
    const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
    const double dist2 = separation2(dx, dy, dz, p.min_dist2);
    if (in_range(dist2, p.re2) && j != i && type[j] != kGhost)
      ni += number_density_pair(dist2, p.re);
  });
  s.p.prs[i] = mps::pressure_of(ni, p.n0, p.A2, p.density);
}

// Pressure gradient (PrsGrdTrm), fluid i: the local minimum pressure first, then
// a_i = (A3 / rho) sum (P_j - Pmin_i) d w / r^2.
inline void pressure_gradient_of(AosState& s, int i) {
  const Params& p = s.params;
  const double* pos = s.p.pos.data();
  const double* prs = s.p.prs.data();
  const int* type = s.p.type.data();
  const double inv_density = 1.0 / p.density;
  const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
  double pmin = prs[i];
  for_each_candidate(s, xi, yi, zi, [&](int j) {
    const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
    const double dist2 = separation2(dx, dy, dz, p.min_dist2);
    if (in_range(dist2, p.re2) && j != i && type[j] != kGhost && prs[j] < pmin) pmin = prs[j];
  });
  double sx = 0.0, sy = 0.0, sz = 0.0;
  for_each_candidate(s, xi, yi, zi, [&](int j) {
    const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
    const double dist2 = separation2(dx, dy, dz, p.min_dist2);
    if (in_range(dist2, p.re2) && j != i && type[j] != kGhost)
      pressure_gradient_pair(dx, dy, dz, dist2, p.re, prs[j] - pmin, sx, sy, sz);
  });
  double* acc = s.p.acc.data();
  acc[3 * i] = sx * inv_density * p.A3;
  acc[3 * i + 1] = sy * inv_density * p.A3;
  acc[3 * i + 2] = sz * inv_density * p.A3;
}

// Correction (UpPcl2), fluid i: u += a dt; x += a dt^2; a = 0; out-of-domain check.
inline void update2_of(AosState& s, int i) {
  const double dt = s.params.dt;
  double* pos = s.p.pos.data();
  double* vel = s.p.vel.data();
  double* acc = s.p.acc.data();
  for (int k = 0; k < 3; ++k) vel[3 * i + k] += acc[3 * i + k] * dt;
  for (int k = 0; k < 3; ++k) pos[3 * i + k] += acc[3 * i + k] * dt * dt;
  for (int k = 0; k < 3; ++k) acc[3 * i + k] = 0.0;
  make_ghost_if_outside(s, i);
}

// Pressure of non-ghost i, or 0 on a wall particle the fluid is far from (dry_walls.hpp).
inline void pressure_unless_dry(AosState& s, const std::vector<unsigned char>& wet, int i) {
  const double* x = s.p.pos.data();
  if (dry_wall(s.params, wet, s.p.type[i], x[3 * i], x[3 * i + 1], x[3 * i + 2]))
    s.p.prs[i] = 0.0;
  else
    pressure_of(s, i);
}

inline std::vector<unsigned char> wet_buckets(const AosState& s) {
  const double* x = s.p.pos.data();
  return wet_buckets_if_skipping(s.params, static_cast<int>(s.p.size()), s.p.type.data(), x, x + 1,
                                 x + 2, 3);
}

// The loops around the per-particle functions, so that aos_serial and aos_omp differ in the
// loop only: f(i) for every fluid particle or every non-ghost one, in order (each), or split
// over the threads of an OpenMP parallel region (each_shared): by the tuned schedule
// (schedule(runtime)) or evenly (kernels with the same work a particle).
enum class Over { fluid, non_ghost };
enum class Split { tuned, even };

inline bool selected(Over over, int type) {
  return over == Over::fluid ? type == kFluid : type != kGhost;
}

template <class F>
inline void each(AosState& s, Over over, F f) {
  const int n = static_cast<int>(s.p.size());
  for (int i = 0; i < n; ++i)
    if (selected(over, s.p.type[i])) f(i);
}

#ifdef _OPENMP  // aos_serial is built without OpenMP
template <class F>
inline void each_shared(AosState& s, Over over, Split split, F f) {
  const int n = static_cast<int>(s.p.size());
  if (split == Split::tuned) {
#pragma omp for schedule(runtime)
    for (int i = 0; i < n; ++i)
      if (selected(over, s.p.type[i])) f(i);
  } else {
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
      if (selected(over, s.p.type[i])) f(i);
  }
}
#endif

}  // namespace mps::aos
