// AVX-512F single-precision (16-lane) versions of the pair interactions in
// kernels/pair_interactions.hpp, lane by lane in the same order of operations as the scalar
// code run in float; inactive lanes are masked, never branched on. Include only from
// translation units compiled with -mavx512f (internal linkage, as variants/common/avx512.hpp).
#pragma once

#include <immintrin.h>

namespace mps::simd16 {
namespace {

// w = re / r - 1 on the active lanes (0 elsewhere).
inline __m512 weight(__mmask16 m, __m512 dist2, __m512 re) {
  const __m512 r = _mm512_maskz_sqrt_ps(m, dist2);
  return _mm512_maskz_sub_ps(m, _mm512_maskz_div_ps(m, re, r), _mm512_set1_ps(1.0f));
}

// Lanes whose candidate index (16 int32 in idx) differs from i.
inline __mmask16 not_self(__mmask16 m, __m512i idx, int i) {
  return _mm512_mask_cmpneq_epi32_mask(m, idx, _mm512_set1_epi32(i));
}

inline __mmask16 below(__mmask16 m, __m512 dist2, __m512 radius2) {
  return _mm512_mask_cmp_ps_mask(m, dist2, radius2, _CMP_LT_OQ);
}

// dx*dx + dy*dy + dz*dz left to right, floored at floor2 (a NaN distance stays NaN).
inline __m512 separation2(__m512 dx, __m512 dy, __m512 dz, __m512 floor2) {
  const __m512 d2 = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)),
                                  _mm512_mul_ps(dz, dz));
  return _mm512_max_ps(floor2, d2);
}

inline __m512 add_product(__m512 sum, __mmask16 m, __m512 a, __m512 b) {
  return _mm512_mask_add_ps(sum, m, sum, _mm512_mul_ps(a, b));
}

// Viscosity: s += (u_j - u_i) w.
inline void viscosity_pair(__mmask16 m, __m512 dist2, __m512 re, __m512 du, __m512 dv, __m512 dw,
                           __m512& sx, __m512& sy, __m512& sz) {
  const __m512 w = weight(m, dist2, re);
  sx = add_product(sx, m, du, w);
  sy = add_product(sy, m, dv, w);
  sz = add_product(sz, m, dw, w);
}

// Collision, du = u_i - u_j: lanes with f = du . d > 0 add d f (collision_mass / r^2) to the
// removed velocity, subtracted after the reduction (as the 8-lane version).
inline void collision_pair(__mmask16 m, __m512 dx, __m512 dy, __m512 dz, __m512 dist2, __m512 du,
                           __m512 dv, __m512 dw, __m512 collision_mass, __m512& rx, __m512& ry,
                           __m512& rz) {
  __m512 f = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(du, dx), _mm512_mul_ps(dv, dy)),
                           _mm512_mul_ps(dw, dz));
  m = _mm512_mask_cmp_ps_mask(m, f, _mm512_setzero_ps(), _CMP_GT_OQ);
  f = _mm512_mul_ps(f, _mm512_maskz_div_ps(m, collision_mass, dist2));
  rx = add_product(rx, m, dx, f);
  ry = add_product(ry, m, dy, f);
  rz = add_product(rz, m, dz, f);
}

// Pressure gradient: s += d w (P_j - Pmin) / r^2.
inline void pressure_gradient_pair(__mmask16 m, __m512 dx, __m512 dy, __m512 dz, __m512 dist2,
                                   __m512 re, __m512 dp, __m512& sx, __m512& sy, __m512& sz) {
  const __m512 w = _mm512_mul_ps(weight(m, dist2, re), _mm512_maskz_div_ps(m, dp, dist2));
  sx = add_product(sx, m, dx, w);
  sy = add_product(sy, m, dy, w);
  sz = add_product(sz, m, dz, w);
}

// Number density (MkPrs) at one particle: the sum of w over the candidates closer than re, in
// the batches (live lanes, dist2) that walk(add) hands to add.
template <class Walk>
inline float number_density(float re, float re2, Walk&& walk) {
  const __m512 vre = _mm512_set1_ps(re), vre2 = _mm512_set1_ps(re2);
  __m512 ni = _mm512_setzero_ps();
  walk([&](const auto& b) {
    const __mmask16 m = below(b.live, b.dist2, vre2);
    ni = _mm512_mask_add_ps(ni, m, ni, weight(m, b.dist2, vre));
  });
  return _mm512_reduce_add_ps(ni);
}

// 1/r from r^2: the 14-bit estimate (vrsqrt14ps) refined by one Newton step
// y <- y (3/2 - (r^2/2) y y), 14 -> 28 correct bits, then float rounding: within 4 ulp of
// 1/sqrt (tests/test_nlist.cpp), no square root or division.
inline __m512 inverse_distance(__m512 dist2) {
  const __m512 half = _mm512_mul_ps(dist2, _mm512_set1_ps(0.5f));
  const __m512 y = _mm512_rsqrt14_ps(dist2);
  return _mm512_mul_ps(y, _mm512_fnmadd_ps(_mm512_mul_ps(half, y), y, _mm512_set1_ps(1.5f)));
}

// The from-1/r forms of kernels/pair_interactions.hpp, lane by lane.
inline __m512 weight_from_inverse(__mmask16 m, __m512 inv_dist, __m512 re) {
  return _mm512_maskz_sub_ps(m, _mm512_mul_ps(re, inv_dist), _mm512_set1_ps(1.0f));
}

inline void viscosity_pair_from_inverse(__mmask16 m, __m512 inv_dist, __m512 re, __m512 du,
                                        __m512 dv, __m512 dw, __m512& sx, __m512& sy, __m512& sz) {
  const __m512 w = weight_from_inverse(m, inv_dist, re);
  sx = add_product(sx, m, du, w);
  sy = add_product(sy, m, dv, w);
  sz = add_product(sz, m, dw, w);
}

inline __mmask16 tail_mask(int remaining) {
  return remaining >= 16 ? static_cast<__mmask16>(0xFFFF)
                         : static_cast<__mmask16>((1u << remaining) - 1);
}

}  // namespace
}  // namespace mps::simd16
