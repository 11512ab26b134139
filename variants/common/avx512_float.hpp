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

inline __mmask16 tail_mask(int remaining) {
  return remaining >= 16 ? static_cast<__mmask16>(0xFFFF)
                         : static_cast<__mmask16>((1u << remaining) - 1);
}

}  // namespace
}  // namespace mps::simd16
