// AVX-512F versions of the pair interactions in kernels/pair_interactions.hpp, lane by lane in
// the same order of operations; inactive lanes are masked, never branched on. Include only
// from translation units compiled with -mavx512f; everything here has internal linkage so no
// AVX-512 code can be merged into baseline callers.
#pragma once

#include <immintrin.h>

#include "variants/common/avx512_lanes.hpp"

namespace mps::simd {
namespace {

using namespace avx512_lanes;  // the pair interactions, on 8 double lanes

// Lanes whose candidate index differs from i (lanes given as 8 int32 in idx).
inline __mmask8 not_self(__mmask8 m, __m256i idx, int i) {
  const __mmask16 ne =
      _mm512_mask_cmpneq_epi32_mask(m, _mm512_castsi256_si512(idx), _mm512_set1_epi32(i));
  return static_cast<__mmask8>(ne);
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

inline __mmask8 tail_mask(int remaining) {
  return remaining >= 8 ? static_cast<__mmask8>(0xFF)
                        : static_cast<__mmask8>((1u << remaining) - 1);
}

}  // namespace
}  // namespace mps::simd
