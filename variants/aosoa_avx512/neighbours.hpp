// aosoa_avx512 candidate walks: the 27 buckets' AoSoA blocks streamed 8 double slots or 16 float
// ones at a time with aligned loads (no gathers); masks for the tail, empty or left slots and
// j != i. AVX-512 translation units only.
#pragma once

#include "variants/aosoa_avx512/state.hpp"
#include "variants/common/aosoa_candidates.hpp"
#include "variants/common/avx512.hpp"
#include "variants/common/avx512_float.hpp"

namespace mps::aosoa_avx512 {
namespace {

using CandidateBatch = AosoaCandidates<__m512d, __mmask8>;
using FloatCandidateBatch = AosoaCandidates<__m512, __mmask16>;

template <class F>
inline void for_each_block(const AosoaState& s, int i, const double* x, F&& f) {
  const Params& p = s.params;
  const double xi = x[0], yi = x[1], zi = x[2];
  const auto [ix, iy, iz] = bucket_coords(p, xi, yi, zi);
  const double* pos = s.block_pos.data();
  const int* index = s.slot_index.data();
  const int* used = s.used.data();
  const __m512d vx = _mm512_set1_pd(xi), vy = _mm512_set1_pd(yi), vz = _mm512_set1_pd(zi);
  const __m512d floor2 = _mm512_set1_pd(p.min_dist2);
  for (int jz = iz - 1; jz <= iz + 1; ++jz)
    for (int jy = iy - 1; jy <= iy + 1; ++jy)
      for (int jx = ix - 1; jx <= ix + 1; ++jx) {
        const int b = jz * p.nbxy + jy * p.nbx + jx;
        const long first = static_cast<long>(b) * s.capacity;
        for (int k = 0; k < used[b]; k += AosoaState::kLanes) {
          CandidateBatch blk;
          blk.slot = first + k;
          blk.group = AosoaState::block_offset(blk.slot);
          const __m512i idx = _mm512_castsi256_si512(
              _mm256_load_si256(reinterpret_cast<const __m256i*>(index + blk.slot)));
          const __mmask8 filled = static_cast<__mmask8>(_mm512_mask_cmpge_epi32_mask(
              simd::tail_mask(used[b] - k), idx, _mm512_setzero_si512()));
          blk.live = simd::not_self(filled, _mm512_castsi512_si256(idx), i) & s.lane_mask;
          blk.dx = _mm512_sub_pd(_mm512_load_pd(pos + blk.group), vx);
          blk.dy = _mm512_sub_pd(_mm512_load_pd(pos + blk.group + 8), vy);
          blk.dz = _mm512_sub_pd(_mm512_load_pd(pos + blk.group + 16), vz);
          blk.dist2 = simd::separation2(blk.dx, blk.dy, blk.dz, floor2);
          f(blk);
        }
      }
}

// The float blocks: mixed takes particle i's coordinates relative to each bucket's corner (in
// double, then rounded), so dx is a difference of two small floats.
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
          FloatCandidateBatch blk;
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
}  // namespace mps::aosoa_avx512
