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

inline __mmask8 tail_mask(int remaining) {
  return remaining >= 8 ? static_cast<__mmask8>(0xFF)
                        : static_cast<__mmask8>((1u << remaining) - 1);
}

}  // namespace
}  // namespace mps::simd
