// AVX-512F single-precision (16-lane) versions of the pair interactions in
// kernels/pair_interactions.hpp, lane by lane in the same order of operations as the scalar
// code run in float; inactive lanes are masked, never branched on. Include only from
// translation units compiled with -mavx512f (internal linkage, as variants/common/avx512.hpp).
#pragma once

#include <immintrin.h>

#include "variants/common/avx512_lanes.hpp"

namespace mps::simd16 {
namespace {

using namespace avx512_lanes;  // the pair interactions, on 16 float lanes

// Lanes whose candidate index (16 int32 in idx) differs from i.
inline __mmask16 not_self(__mmask16 m, __m512i idx, int i) {
  return _mm512_mask_cmpneq_epi32_mask(m, idx, _mm512_set1_epi32(i));
}

// 1/r from r^2: the 14-bit estimate (vrsqrt14ps) refined by one Newton step
// y <- y (3/2 - (r^2/2) y y), 14 -> 28 correct bits, then float rounding: within 4 ulp of
// 1/sqrt (tests/test_nlist.cpp), no square root or division.
inline __m512 inverse_distance(__m512 dist2) {
  const __m512 half = _mm512_mul_ps(dist2, _mm512_set1_ps(0.5f));
  const __m512 y = _mm512_rsqrt14_ps(dist2);
  return _mm512_mul_ps(y, _mm512_fnmadd_ps(_mm512_mul_ps(half, y), y, _mm512_set1_ps(1.5f)));
}

inline __mmask16 tail_mask(int remaining) {
  return remaining >= 16 ? static_cast<__mmask16>(0xFFFF)
                         : static_cast<__mmask16>((1u << remaining) - 1);
}

}  // namespace
}  // namespace mps::simd16
