// The AVX-512F pair interactions of kernels/pair_interactions.hpp written once for both lane
// widths (8 doubles under an __mmask8, 16 floats under an __mmask16), each operation an overload
// of the one intrinsic that width uses, so either width runs the scalar code's order of
// operations lane by lane. Include only from translation units compiled with -mavx512f; all
// of it has internal linkage (see variants/common/avx512.hpp).
#pragma once

#include <immintrin.h>

namespace mps::avx512_lanes {
namespace {

// The intrinsics the pair terms use, once for each width: V lanes of Real under a Mask, the
// intrinsics' suffix sfx (pd or ps).
#define MPS_AVX512_PRIMITIVES(V, Mask, Real, sfx)                                  \
  inline V add(V a, V b) {                                                         \
    return _mm512_add_##sfx(a, b);                                                 \
  }                                                                                \
  inline V load(const Real* p) {                                                   \
    return _mm512_load_##sfx(p);                                                   \
  }                                                                                \
  inline V sub(V a, V b) {                                                         \
    return _mm512_sub_##sfx(a, b);                                                 \
  }                                                                                \
  inline V mul(V a, V b) {                                                         \
    return _mm512_mul_##sfx(a, b);                                                 \
  }                                                                                \
  inline V max(V a, V b) {                                                         \
    return _mm512_max_##sfx(a, b);                                                 \
  }                                                                                \
  inline V mask_add(V src, Mask m, V a, V b) {                                     \
    return _mm512_mask_add_##sfx(src, m, a, b);                                    \
  }                                                                                \
  inline V maskz_sub(Mask m, V a, V b) {                                           \
    return _mm512_maskz_sub_##sfx(m, a, b);                                        \
  }                                                                                \
  inline V maskz_div(Mask m, V a, V b) {                                           \
    return _mm512_maskz_div_##sfx(m, a, b);                                        \
  }                                                                                \
  inline V mask_min(V src, Mask m, V a, V b) {                                     \
    return _mm512_mask_min_##sfx(src, m, a, b);                                    \
  }                                                                                \
  inline V maskz_sqrt(Mask m, V a) {                                               \
    return _mm512_maskz_sqrt_##sfx(m, a);                                          \
  }                                                                                \
  inline Mask mask_less(Mask m, V a, V b) {                                        \
    return _mm512_mask_cmp_##sfx##_mask(m, a, b, _CMP_LT_OQ);                      \
  }                                                                                \
  inline Mask mask_positive(Mask m, V a) {                                         \
    return _mm512_mask_cmp_##sfx##_mask(m, a, _mm512_setzero_##sfx(), _CMP_GT_OQ); \
  }                                                                                \
  inline V splat(Real x) {                                                         \
    return _mm512_set1_##sfx(x);                                                   \
  }                                                                                \
  inline Real reduce_min(V a) {                                                    \
    return _mm512_reduce_min_##sfx(a);                                             \
  }                                                                                \
  inline Real reduce_add(V a) {                                                    \
    return _mm512_reduce_add_##sfx(a);                                             \
  }                                                                                \
  inline V one_like(V) {                                                           \
    return _mm512_set1_##sfx(Real(1));                                             \
  }                                                                                \
  inline V zero_like(V) {                                                          \
    return _mm512_setzero_##sfx();                                                 \
  }

MPS_AVX512_PRIMITIVES(__m512d, __mmask8, double, pd)
MPS_AVX512_PRIMITIVES(__m512, __mmask16, float, ps)
#undef MPS_AVX512_PRIMITIVES

// w = re / r - 1 on the active lanes (0 elsewhere).
template <class V, class Mask>
inline V weight(Mask m, V dist2, V re) {
  const V r = maskz_sqrt(m, dist2);
  return maskz_sub(m, maskz_div(m, re, r), one_like(re));
}

template <class V, class Mask>
inline Mask below(Mask m, V dist2, V radius2) {
  return mask_less(m, dist2, radius2);
}

// dx*dx + dy*dy + dz*dz, evaluated left to right as the scalar code does, floored at floor2
// (max returns its second operand when one is NaN, so a NaN distance stays NaN).
template <class V>
inline V separation2(V dx, V dy, V dz, V floor2) {
  const V d2 = add(add(mul(dx, dx), mul(dy, dy)), mul(dz, dz));
  return max(floor2, d2);
}

// sum += a * b on the active lanes.
template <class V, class Mask>
inline V add_product(V sum, Mask m, V a, V b) {
  return mask_add(sum, m, sum, mul(a, b));
}

// Viscosity: s += (u_j - u_i) w.
template <class V, class Mask>
inline void viscosity_pair(Mask m, V dist2, V re, V du, V dv, V dw, V& sx, V& sy, V& sz) {
  const V w = weight(m, dist2, re);
  sx = add_product(sx, m, du, w);
  sy = add_product(sy, m, dv, w);
  sz = add_product(sz, m, dw, w);
}

// Collision, with du = u_i - u_j: lanes where f = du . d > 0 add d f (collision_mass / r^2) to
// the removed velocity (the scalar code subtracts each term at once; here they are summed per
// lane and subtracted after the reduction).
template <class V, class Mask>
inline void collision_pair(Mask m, V dx, V dy, V dz, V dist2, V du, V dv, V dw, V collision_mass,
                           V& rx, V& ry, V& rz) {
  V f = add(add(mul(du, dx), mul(dv, dy)), mul(dw, dz));
  m = mask_positive(m, f);
  f = mul(f, maskz_div(m, collision_mass, dist2));
  rx = add_product(rx, m, dx, f);
  ry = add_product(ry, m, dy, f);
  rz = add_product(rz, m, dz, f);
}

// Pressure gradient: s += d w (P_j - Pmin) / r^2.
template <class V, class Mask>
inline void pressure_gradient_pair(Mask m, V dx, V dy, V dz, V dist2, V re, V dp, V& sx, V& sy,
                                   V& sz) {
  const V w = mul(weight(m, dist2, re), maskz_div(m, dp, dist2));
  sx = add_product(sx, m, dx, w);
  sy = add_product(sy, m, dy, w);
  sz = add_product(sz, m, dz, w);
}

// Number density (MkPrs) at one particle: the sum of w over the candidates closer than re, in
// the batches (live lanes, dist2) that walk(add) hands to add.
template <class Real, class Walk>
inline Real number_density(Real re, Real re2, Walk&& walk) {
  const auto vre = splat(re), vre2 = splat(re2);
  auto ni = zero_like(vre);
  walk([&](const auto& b) {
    const auto m = below(b.live, b.dist2, vre2);
    ni = mask_add(ni, m, ni, weight(m, b.dist2, vre));
  });
  return reduce_add(ni);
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

// 1/r from r^2: the 14-bit estimate (vrsqrt14ps) refined by one Newton step
// y <- y (3/2 - (r^2/2) y y), 14 -> 28 correct bits, then float rounding: within 4 ulp of
// 1/sqrt (tests/test_nlist.cpp), no square root or division.
inline __m512 inverse_distance(__m512 dist2) {
  const __m512 half = _mm512_mul_ps(dist2, _mm512_set1_ps(0.5f));
  const __m512 y = _mm512_rsqrt14_ps(dist2);
  return _mm512_mul_ps(y, _mm512_fnmadd_ps(_mm512_mul_ps(half, y), y, _mm512_set1_ps(1.5f)));
}

// The from-1/r forms of kernels/pair_interactions.hpp, lane by lane.
template <class V, class Mask>
inline V weight_from_inverse(Mask m, V inv_dist, V re) {
  return maskz_sub(m, mul(re, inv_dist), one_like(re));
}

template <class V, class Mask>
inline void viscosity_pair_from_inverse(Mask m, V inv_dist, V re, V du, V dv, V dw, V& sx, V& sy,
                                        V& sz) {
  const V w = weight_from_inverse(m, inv_dist, re);
  sx = add_product(sx, m, du, w);
  sy = add_product(sy, m, dv, w);
  sz = add_product(sz, m, dw, w);
}

// The pressure gradient's shared part at one list slot (kernels/pair_interactions.hpp,
// pressure_gradient_terms_from_inverse): Pmin over the in-range lanes, P_j first so that a NaN
// P_j is ignored as in the scalar `if (P_j < Pmin)` (min returns its second operand on a NaN);
// q = w / r^2 from 1/r; sum d q into b. Returns d q in qx, qy, qz for the P-weighted sum.
template <class V, class Mask>
inline void gradient_slot(Mask m, V dx, V dy, V dz, V dist2, V re, V pj, V& lowest, V& bx, V& by,
                          V& bz, V& qx, V& qy, V& qz) {
  lowest = mask_min(lowest, m, pj, lowest);
  const V inv = inverse_distance(dist2);
  const V q = mul(weight_from_inverse(m, inv, re), mul(inv, inv));
  qx = mul(dx, q), qy = mul(dy, q), qz = mul(dz, q);
  bx = mask_add(bx, m, bx, qx), by = mask_add(by, m, by, qy), bz = mask_add(bz, m, bz, qz);
}

}  // namespace
}  // namespace mps::avx512_lanes
