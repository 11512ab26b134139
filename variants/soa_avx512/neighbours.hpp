// soa_avx512 candidate walks: 9 contiguous (y, z) rows of 3 buckets each, indices loaded from
// the cell list, types and coordinates gathered; 8 double candidates a block, or 16 float ones.
// fp32 gathers float coordinates; mixed gathers the double ones 8 at a time, subtracts particle
// i's in double and rounds the differences to float, so precision does not depend on where the
// tank sits. AVX-512 translation units only.
#pragma once

#include "variants/common/avx512.hpp"
#include "variants/common/avx512_float.hpp"
#include "variants/soa_avx512/state.hpp"

namespace mps::soa_avx512 {
namespace {

// One register of candidates (a list slot per lane, or neighbours of one particle) and their
// separations from the target particles; the live lanes hold a candidate.
struct CandidateBatch {
  __m256i idx;    // candidate particle ids
  __mmask8 live;  // lanes holding a candidate that is not i and not a ghost
  __m512d dx, dy, dz, dist2;
};

// f(const CandidateBatch&) for every 8 candidates around particle i, in the textbook's order.
template <class F>
inline void for_each_block(const SoaState& s, int i, F&& f) {
  const Params& p = s.params;
  const double xi = s.x[i], yi = s.y[i], zi = s.z[i];
  const auto [ix, iy, iz] = bucket_coords(p, xi, yi, zi);
  const int* start = s.bucket_start.data();
  const int* list = s.bucket_particles.data();
  const double *x = s.x.data(), *y = s.y.data(), *z = s.z.data();
  const int* type = s.type.data();
  const __m512d vx = _mm512_set1_pd(xi), vy = _mm512_set1_pd(yi), vz = _mm512_set1_pd(zi);
  const __m512d floor2 = _mm512_set1_pd(p.min_dist2);
  const __m512i ghost = _mm512_set1_epi32(kGhost);
  for (int jz = iz - 1; jz <= iz + 1; ++jz)
    for (int jy = iy - 1; jy <= iy + 1; ++jy) {
      const int b = jz * p.nbxy + jy * p.nbx + ix - 1;
      const int end = start[b + 3];
      for (int k = start[b]; k < end; k += 8) {
        const __mmask8 tail = simd::tail_mask(end - k);
        CandidateBatch blk;
        blk.idx = _mm512_castsi512_si256(_mm512_maskz_loadu_epi32(tail, list + k));
        const __m512i types =
            _mm512_mask_i32gather_epi32(ghost, tail, _mm512_castsi256_si512(blk.idx), type, 4);
        blk.live =
            simd::not_self(static_cast<__mmask8>(_mm512_mask_cmpneq_epi32_mask(tail, types, ghost)),
                           blk.idx, i) &
            s.lane_mask;
        const __m512d zero = _mm512_setzero_pd();
        blk.dx = _mm512_sub_pd(_mm512_mask_i32gather_pd(zero, tail, blk.idx, x, 8), vx);
        blk.dy = _mm512_sub_pd(_mm512_mask_i32gather_pd(zero, tail, blk.idx, y, 8), vy);
        blk.dz = _mm512_sub_pd(_mm512_mask_i32gather_pd(zero, tail, blk.idx, z, 8), vz);
        blk.dist2 = simd::separation2(blk.dx, blk.dy, blk.dz, floor2);
        f(blk);
      }
    }
}

inline __m512d gather(const CandidateBatch& b, __mmask8 m, const double* a) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, b.idx, a, 8);
}

// The same on 16 float lanes (soa_avx512_fp32, soa_avx512_mixed).
struct FloatCandidateBatch {
  __m512i idx;     // candidate particle ids
  __mmask16 live;  // lanes holding a candidate that is not i and not a ghost
  __m512 dx, dy, dz, dist2;
};

inline __m512 gather(const FloatCandidateBatch& b, __mmask16 m, const float* a) {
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
        FloatCandidateBatch blk;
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
}  // namespace mps::soa_avx512
