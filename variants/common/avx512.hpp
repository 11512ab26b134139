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

// dx*dx + dy*dy + dz*dz, evaluated left to right as the scalar code does.
inline __m512d norm2(__m512d dx, __m512d dy, __m512d dz) {
  return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                       _mm512_mul_pd(dz, dz));
}

// sum += a * b on the active lanes.
inline __m512d add_product(__m512d sum, __mmask8 m, __m512d a, __m512d b) {
  return _mm512_mask_add_pd(sum, m, sum, _mm512_mul_pd(a, b));
}

inline __mmask8 tail_mask(int remaining) {
  return remaining >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << remaining) - 1);
}

}  // namespace
}  // namespace mps::simd
