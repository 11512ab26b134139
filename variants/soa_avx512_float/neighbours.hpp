// soa_avx512_float candidate walk: 9 contiguous rows of 3 buckets, 16 candidates a block, ids
// loaded from the cell list, types gathered. fp32 gathers float coordinates; mixed gathers the
// double ones 8 at a time, subtracts particle i's in double and rounds the differences to
// float, so precision does not depend on where the tank sits. AVX-512 translation units only.
#pragma once

#include "variants/common/avx512_float.hpp"
#include "variants/soa_avx512_float/state.hpp"

namespace mps::soa_avx512_float {
namespace {

// One register of candidates (a list slot per lane, or neighbours of one particle) and their
// separations from the target particles; the live lanes hold a candidate.
struct CandidateBatch {
  __m512i idx;     // candidate particle ids
  __mmask16 live;  // lanes holding a candidate that is not i and not a ghost
  __m512 dx, dy, dz, dist2;
};

inline __m512 gather(const CandidateBatch& b, __mmask16 m, const float* a) {
  return _mm512_mask_i32gather_ps(_mm512_setzero_ps(), m, b.idx, a, 4);
}

// x_j - x_i for 16 candidates: in double, then rounded (mixed).
inline __m512 relative(__m512i idx, __mmask16 tail, const double* a, __m512d ai) {
  const __m512d lo =
      _mm512_sub_pd(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), static_cast<__mmask8>(tail),
                                             _mm512_castsi512_si256(idx), a, 8),
                    ai);
  const __m512d hi =
      _mm512_sub_pd(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), static_cast<__mmask8>(tail >> 8),
                                             _mm512_extracti64x4_epi64(idx, 1), a, 8),
                    ai);
  return _mm512_castpd_ps(
      _mm512_insertf64x4(_mm512_castps_pd(_mm512_castps256_ps512(_mm512_cvtpd_ps(lo))),
                         _mm256_castps_pd(_mm512_cvtpd_ps(hi)), 1));
}

template <FloatMode M, class F>
inline void for_each_block(const SoaFloatState<M>& s, int i, F&& f) {
  const Params& p = s.params;
  const auto [ix, iy, iz] = bucket_coords(p, s.x[i], s.y[i], s.z[i]);
  const int* start = s.bucket_start.data();
  const int* list = s.bucket_particles.data();
  const __m512 floor2 = _mm512_set1_ps(static_cast<float>(p.min_dist2));
  [[maybe_unused]] const __m512 vx = _mm512_set1_ps(static_cast<float>(s.x[i])),
                                vy = _mm512_set1_ps(static_cast<float>(s.y[i])),
                                vz = _mm512_set1_ps(static_cast<float>(s.z[i]));
  [[maybe_unused]] const __m512d dx = _mm512_set1_pd(s.x[i]), dy = _mm512_set1_pd(s.y[i]),
                                 dz = _mm512_set1_pd(s.z[i]);
  const __m512i ghost = _mm512_set1_epi32(kGhost);
  for (int jz = iz - 1; jz <= iz + 1; ++jz)
    for (int jy = iy - 1; jy <= iy + 1; ++jy) {
      const int b = jz * p.nbxy + jy * p.nbx + ix - 1;
      const int end = start[b + 3];
      for (int k = start[b]; k < end; k += 16) {
        const __mmask16 tail = simd16::tail_mask(end - k);
        CandidateBatch blk;
        blk.idx = _mm512_maskz_loadu_epi32(tail, list + k);
        const __m512i types = _mm512_mask_i32gather_epi32(ghost, tail, blk.idx, s.type.data(), 4);
        blk.live = simd16::not_self(_mm512_mask_cmpneq_epi32_mask(tail, types, ghost), blk.idx, i) &
                   s.lane_mask;
        if constexpr (M == FloatMode::fp32) {
          blk.dx = _mm512_sub_ps(
              _mm512_mask_i32gather_ps(_mm512_setzero_ps(), tail, blk.idx, s.xf.data(), 4), vx);
          blk.dy = _mm512_sub_ps(
              _mm512_mask_i32gather_ps(_mm512_setzero_ps(), tail, blk.idx, s.yf.data(), 4), vy);
          blk.dz = _mm512_sub_ps(
              _mm512_mask_i32gather_ps(_mm512_setzero_ps(), tail, blk.idx, s.zf.data(), 4), vz);
        } else {
          blk.dx = relative(blk.idx, tail, s.x.data(), dx);
          blk.dy = relative(blk.idx, tail, s.y.data(), dy);
          blk.dz = relative(blk.idx, tail, s.z.data(), dz);
        }
        blk.dist2 = simd16::separation2(blk.dx, blk.dy, blk.dz, floor2);
        f(blk);
      }
    }
}

}  // namespace
}  // namespace mps::soa_avx512_float
