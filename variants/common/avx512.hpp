// AVX-512F versions of the pair interactions in kernels/pair_interactions.hpp, lane by lane in
// the same order of operations; inactive lanes are masked, never branched on. Include only
// from translation units compiled with -mavx512f; everything here has internal linkage so no
// AVX-512 code can be merged into baseline callers.
#pragma once

#include <immintrin.h>

namespace mps::simd {
namespace {

// w = re / r - 1 on the active lanes (0 elsewhere).
inline __m512d weight(__mmask8 m, __m512d dist2, __m512d re) {
  const __m512d r = _mm512_maskz_sqrt_pd(m, dist2);
  return _mm512_maskz_sub_pd(m, _mm512_maskz_div_pd(m, re, r), _mm512_set1_pd(1.0));
}

// Lanes whose candidate index differs from i (lanes given as 8 int32 in idx).
inline __mmask8 not_self(__mmask8 m, __m256i idx, int i) {
  const __mmask16 ne =
      _mm512_mask_cmpneq_epi32_mask(m, _mm512_castsi256_si512(idx), _mm512_set1_epi32(i));
  return static_cast<__mmask8>(ne);
}

inline __mmask8 below(__mmask8 m, __m512d dist2, __m512d radius2) {
  return _mm512_mask_cmp_pd_mask(m, dist2, radius2, _CMP_LT_OQ);
}

// dx*dx + dy*dy + dz*dz, evaluated left to right as the scalar code does, floored at floor2
// (max returns its second operand when one is NaN, so a NaN distance stays NaN).
inline __m512d separation2(__m512d dx, __m512d dy, __m512d dz, __m512d floor2) {
  const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                   _mm512_mul_pd(dz, dz));
  return _mm512_max_pd(floor2, d2);
}

// sum += a * b on the active lanes.
inline __m512d add_product(__m512d sum, __mmask8 m, __m512d a, __m512d b) {
  return _mm512_mask_add_pd(sum, m, sum, _mm512_mul_pd(a, b));
}

// The pair interactions of kernels/pair_interactions.hpp on 8 candidates (active lanes m).

// Viscosity: s += (u_j - u_i) w.
inline void viscosity_pair(__mmask8 m, __m512d dist2, __m512d re, __m512d du, __m512d dv,
                           __m512d dw, __m512d& sx, __m512d& sy, __m512d& sz) {
  const __m512d w = weight(m, dist2, re);
  sx = add_product(sx, m, du, w);
  sy = add_product(sy, m, dv, w);
  sz = add_product(sz, m, dw, w);
}

// Collision, with du = u_i - u_j: lanes where f = du . d > 0 add d f (collision_mass / r^2) to
// the removed velocity (the scalar code subtracts each term at once; here they are summed per
// lane and subtracted after the reduction).
inline void collision_pair(__mmask8 m, __m512d dx, __m512d dy, __m512d dz, __m512d dist2,
                           __m512d du, __m512d dv, __m512d dw, __m512d collision_mass, __m512d& rx,
                           __m512d& ry, __m512d& rz) {
  __m512d f = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(du, dx), _mm512_mul_pd(dv, dy)),
                            _mm512_mul_pd(dw, dz));
  m = _mm512_mask_cmp_pd_mask(m, f, _mm512_setzero_pd(), _CMP_GT_OQ);
  f = _mm512_mul_pd(f, _mm512_maskz_div_pd(m, collision_mass, dist2));
  rx = add_product(rx, m, dx, f);
  ry = add_product(ry, m, dy, f);
  rz = add_product(rz, m, dz, f);
}

// Pressure gradient: s += d w (P_j - Pmin) / r^2.
inline void pressure_gradient_pair(__mmask8 m, __m512d dx, __m512d dy, __m512d dz, __m512d dist2,
                                   __m512d re, __m512d dp, __m512d& sx, __m512d& sy, __m512d& sz) {
  const __m512d w = _mm512_mul_pd(weight(m, dist2, re), _mm512_maskz_div_pd(m, dp, dist2));
  sx = add_product(sx, m, dx, w);
  sy = add_product(sy, m, dy, w);
  sz = add_product(sz, m, dz, w);
}

// Number density (MkPrs) at one particle: the sum of w over the candidates closer than re, in
// the batches (live lanes, dist2) that walk(add) hands to add.
template <class Walk>
inline double number_density(double re, double re2, Walk&& walk) {
  const __m512d vre = _mm512_set1_pd(re), vre2 = _mm512_set1_pd(re2);
  __m512d ni = _mm512_setzero_pd();
  walk([&](const auto& b) {
    const __mmask8 m = below(b.live, b.dist2, vre2);
    ni = _mm512_mask_add_pd(ni, m, ni, weight(m, b.dist2, vre));
  });
  return _mm512_reduce_add_pd(ni);
}

// 1/r from r^2: the 14-bit estimate (vrsqrt14pd) refined by two Newton steps
// y <- y (3/2 - (r^2/2) y y), each doubling the correct bits (14 -> 28 -> 52, then rounding):
// within 4 ulp of 1/sqrt (tests/test_nlist.cpp), for a fraction of a square root and a division.
inline __m512d inverse_distance(__m512d dist2) {
  const __m512d half = _mm512_mul_pd(dist2, _mm512_set1_pd(0.5)),
                three_halves = _mm512_set1_pd(1.5);
  __m512d y = _mm512_rsqrt14_pd(dist2);
  y = _mm512_mul_pd(y, _mm512_fnmadd_pd(_mm512_mul_pd(half, y), y, three_halves));
  y = _mm512_mul_pd(y, _mm512_fnmadd_pd(_mm512_mul_pd(half, y), y, three_halves));
  return y;
}

// The from-1/r forms of kernels/pair_interactions.hpp, lane by lane.
inline __m512d weight_from_inverse(__mmask8 m, __m512d inv_dist, __m512d re) {
  return _mm512_maskz_sub_pd(m, _mm512_mul_pd(re, inv_dist), _mm512_set1_pd(1.0));
}

inline void viscosity_pair_from_inverse(__mmask8 m, __m512d inv_dist, __m512d re, __m512d du,
                                        __m512d dv, __m512d dw, __m512d& sx, __m512d& sy,
                                        __m512d& sz) {
  const __m512d w = weight_from_inverse(m, inv_dist, re);
  sx = add_product(sx, m, du, w);
  sy = add_product(sy, m, dv, w);
  sz = add_product(sz, m, dw, w);
}

inline __mmask8 tail_mask(int remaining) {
  return remaining >= 8 ? static_cast<__mmask8>(0xFF)
                        : static_cast<__mmask8>((1u << remaining) - 1);
}

}  // namespace
}  // namespace mps::simd
