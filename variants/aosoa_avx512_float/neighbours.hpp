// aosoa_avx512_float candidate walk: the 27 buckets' blocks streamed 16 slots at a time with
// aligned loads; masks for the tail, empty or left slots and j != i. mixed takes particle i's
// coordinates relative to each bucket's corner (in double, then rounded), so dx is a difference
// of two small floats. AVX-512 translation units only.
#pragma once

#include "variants/aosoa_avx512_float/state.hpp"
#include "variants/common/aosoa_candidates.hpp"
#include "variants/common/avx512_float.hpp"

namespace mps::aosoa_avx512_float {
namespace {

using CandidateBatch = AosoaCandidates<__m512, __mmask16>;

template <FloatMode M, class F>
inline void for_each_block(const AosoaFloatState<M>& s, int i, const double* xi, F&& f) {
  const Params& p = s.params;
  const auto [ix, iy, iz] = bucket_coords(p, xi[0], xi[1], xi[2]);
  const float* pos = s.block_pos.data();
  const int* index = s.slot_index.data();
  const int* used = s.used.data();
  const __m512 floor2 = _mm512_set1_ps(static_cast<float>(p.min_dist2));
  __m512 vx = _mm512_set1_ps(static_cast<float>(xi[0]));
  __m512 vy = _mm512_set1_ps(static_cast<float>(xi[1]));
  __m512 vz = _mm512_set1_ps(static_cast<float>(xi[2]));
  for (int jz = iz - 1; jz <= iz + 1; ++jz) {
    if constexpr (M == FloatMode::mixed)
      vz = _mm512_set1_ps(static_cast<float>(xi[2] - s.corner_at(jz, 2)));
    for (int jy = iy - 1; jy <= iy + 1; ++jy) {
      if constexpr (M == FloatMode::mixed)
        vy = _mm512_set1_ps(static_cast<float>(xi[1] - s.corner_at(jy, 1)));
      for (int jx = ix - 1; jx <= ix + 1; ++jx) {
        if constexpr (M == FloatMode::mixed)
          vx = _mm512_set1_ps(static_cast<float>(xi[0] - s.corner_at(jx, 0)));
        const int b = jz * p.nbxy + jy * p.nbx + jx;
        const long first = static_cast<long>(b) * s.capacity;
        for (int k = 0; k < used[b]; k += AosoaFloatState<M>::kLanes) {
          CandidateBatch blk;
          blk.slot = first + k;
          blk.group = AosoaFloatState<M>::block_offset(blk.slot);
          const __m512i idx = _mm512_load_si512(index + blk.slot);
          const __mmask16 filled = _mm512_mask_cmpge_epi32_mask(simd16::tail_mask(used[b] - k), idx,
                                                                _mm512_setzero_si512());
          blk.live = simd16::not_self(filled, idx, i) & s.lane_mask;
          blk.dx = _mm512_sub_ps(_mm512_load_ps(pos + blk.group), vx);
          blk.dy = _mm512_sub_ps(_mm512_load_ps(pos + blk.group + 16), vy);
          blk.dz = _mm512_sub_ps(_mm512_load_ps(pos + blk.group + 32), vz);
          blk.dist2 = simd16::separation2(blk.dx, blk.dy, blk.dz, floor2);
          f(blk);
        }
      }
    }
  }
}

}  // namespace
}  // namespace mps::aosoa_avx512_float
