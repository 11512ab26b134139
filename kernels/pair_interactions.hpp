// Each pair interaction of the EMPS scheme, written once; SIMD variants follow these lane by lane.
#pragma once

#include <cmath>

namespace mps {

// Particle types, as the textbook's Typ[] values.
enum ParticleType : int { kGhost = -1, kFluid = 0, kWall = 1 };

// The weight is singular at r = 0, so every pair's squared distance is floored at
// (kMinSeparation l0)^2 before a weight or a 1/r^2 uses it: coincident particles get a large,
// finite weight and no force along their undefined direction (d = 0), never Inf or NaN. A
// stable flow never brings two particles within 0.01 l0 (collisions act at 0.9 l0), so this
// changes no result of an ordinary run. NaN distances stay NaN.
inline constexpr double kMinSeparation = 0.01;  // in l0

template <class T>
inline T separation2(T dx, T dy, T dz, T floor2) {
  const T d2 = dx * dx + dy * dy + dz * dz;
  return d2 < floor2 ? floor2 : d2;
}

// Kernel weight w(r) = re / r - 1, for 0 < r < re (the caller masks the cutoff).
template <class T>
inline T weight(T dist, T re) {
  return re / dist - T(1);
}

// A pair is a neighbour when j != i, j is not a ghost and r^2 < re^2 (strict).
template <class T>
inline bool in_range(T dist2, T radius2) {
  return dist2 < radius2;
}

// Viscosity (VscTrm): sum += (u_j - u_i) w(r_ij).
template <class T>
inline void viscosity_pair(T dist2, T re, T dux, T duy, T duz, T& sx, T& sy, T& sz) {
  const T w = weight(std::sqrt(dist2), re);
  sx += dux * w;
  sy += duy * w;
  sz += duz * w;
}

// Collision (ChkCol): with d = x_j - x_i and du = u_i - u_j, an approaching pair
// (f = du . d > 0) removes f (1 + e) m_j / ((m_i + m_j) r^2) d from u_i'.
// collision_mass = (1 + e) m_j / (m_i + m_j), evaluated as the textbook does.
template <class T>
inline void collision_pair(T dx, T dy, T dz, T dist2, T dux, T duy, T duz, T collision_mass, T& vx,
                           T& vy, T& vz) {
  T f = dux * dx + duy * dy + duz * dz;
  if (f > T(0)) {
    f *= collision_mass / dist2;
    vx -= dx * f;
    vy -= dy * f;
    vz -= dz * f;
  }
}

template <class T>
inline T collision_mass(T coefficient, T mi, T mj) {
  return coefficient * mj / (mi + mj);
}

// Number density (MkPrs): n_i += w(r_ij).
template <class T>
inline T number_density_pair(T dist2, T re) {
  return weight(std::sqrt(dist2), re);
}

// Equation of state: P = rho A2 (n - n0) when compressed, else 0.
template <class T>
inline T pressure_of(T n, T n0, T A2, T rho) {
  return n > n0 ? (n - n0) * A2 * rho : T(0);
}

// Pressure gradient (PrsGrdTrm): sum += (P_j - Pmin_i) d w(r) / r^2, d = x_j - x_i.
template <class T>
inline void pressure_gradient_pair(T dx, T dy, T dz, T dist2, T re, T dp, T& sx, T& sy, T& sz) {
  T w = weight(std::sqrt(dist2), re);
  w *= dp / dist2;
  sx += dx * w;
  sy += dy * w;
  sz += dz * w;
}

// The same interactions written from 1/r, for variants that get 1/r from one refined
// reciprocal square root instead of a square root and a division (or two); they agree with the
// forms above within rounding (tests/test_pair_interactions.cpp).
template <class T>
inline T weight_from_inverse(T inv_dist, T re) {
  return re * inv_dist - T(1);
}

template <class T>
inline void viscosity_pair_from_inverse(T inv_dist, T re, T dux, T duy, T duz, T& sx, T& sy,
                                        T& sz) {
  const T w = weight_from_inverse(inv_dist, re);
  sx += dux * w;
  sy += duy * w;
  sz += duz * w;
}

// The pressure gradient in one walk: sum (P_j - Pmin) d q = sum P_j d q - Pmin sum d q with
// q = w(r) / r^2, so Pmin (known only after the walk) enters once at the end:
// grad = a - Pmin b with a += P_j d q, b += d q.
template <class T>
inline void pressure_gradient_terms_from_inverse(T dx, T dy, T dz, T inv_dist, T re, T pj,
                                                 T (&a)[3], T (&b)[3]) {
  const T q = weight_from_inverse(inv_dist, re) * (inv_dist * inv_dist);
  const T d[3] = {dx, dy, dz};
  for (int c = 0; c < 3; ++c) {
    const T dq = d[c] * q;
    b[c] += dq;
    a[c] += dq * pj;
  }
}

}  // namespace mps
