// soa_avx512 candidate walk: 9 contiguous (y, z) rows of 3 buckets each, 8 candidates a block,
// indices loaded from the cell list and coordinates gathered. AVX-512 translation units only.
#pragma once

#include "variants/common/avx512.hpp"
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

// f(const CandidateBatch&) for every 8 candidates around (xi, yi, zi), in the textbook's order.
template <class F>
inline void for_each_block(const SoaState& s, int i, double xi, double yi, double zi, F&& f) {
  const Params& p = s.params;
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

}  // namespace
}  // namespace mps::soa_avx512
