// nlist_avx512's wall sums: the walls' number densities added from the fluid's walk in fixed
// point, per thread, so that they are the same bits for any thread count or schedule.
// AVX-512 translation units only.
#pragma once

#include <omp.h>

#include <cstddef>

#include "variants/common/avx512.hpp"
#include "variants/common/nlist_schedule.hpp"
#include "variants/common/nlist_wall_sums.hpp"
#include "variants/nlist_avx512/list_walk.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {
namespace {

// WallSums' rounding of a scaled weight.
struct RoundScaled {
  long long operator()(const double* scaled) const {
    return _mm_cvtsd_si64(_mm_load_sd(scaled));  // rounds to nearest
  }
};

// The walls' fluid densities from the fluid's walk (NlistState::walls_from_fluid_walk), added
// as integers in units of 2^-48 (each weight rounded once, by at most 2^-49 = 1.8e-15, about
// 1e-16 of n0: the size of fp64's own rounding of such sums), so a wall's sum does not depend
// on which thread or in what order its pairs come. A thread's sum for one wall overflows only
// past 2^15 (2,000 n0, far beyond any state the guard lets run). The walk
// only appends (wall, weight) to a small buffer with compress stores; the buffer is added to
// the sums when full and after the walk, away from the gathers (scattered adds among them cost
// several times more). The sums stay zero between walks: each thread notes the span of walls
// it touched, and the finish reads and clears only that. (The buffer's room: a compress store
// writes 16 indices.)
using WallSums = nlist_wall_sums::WallSums<16, RoundScaled>;
using nlist_wall_sums::attach_wall_sums;
using nlist_wall_sums::kWallSumScale;
using nlist_wall_sums::size_wall_sums;

// Appends the in-range weights w of slot b whose neighbour is a wall.
inline void add_to_walls(WallSums& mine, const CandidateBatch& b, __mmask8 in_range, __m512d w) {
  const __m512i idx = _mm512_zextsi256_si512(b.idx);
  const __mmask16 to_walls =
      _mm512_mask_cmplt_epi32_mask(in_range, idx, _mm512_set1_epi32(mine.walls));
  if (!to_walls) return;
  // Compress in registers and store whole registers (the room allows it).
  _mm512_storeu_si512(mine.wall + mine.count, _mm512_maskz_compress_epi32(to_walls, idx));
  _mm512_storeu_pd(mine.scaled + mine.count,
                   _mm512_maskz_compress_pd(static_cast<__mmask8>(to_walls),
                                            _mm512_mul_pd(w, _mm512_set1_pd(kWallSumScale))));
  mine.count += __builtin_popcount(to_walls);
  if (mine.count > WallSums::kCapacity - 8) mine.flush();
}

// One slot's number-density terms: into ni for the lanes' particles, and to their walls.
inline void add_number_density(WallSums& mine, const CandidateBatch& b, __m512d re, __m512d re2,
                               __m512d& ni) {
  const __mmask8 in_range = simd::below(b.live, b.dist2, re2);
  const __m512d w = simd::weight_from_inverse(in_range, simd::inverse_distance(b.dist2), re);
  ni = _mm512_mask_add_pd(ni, in_range, ni, w);
  add_to_walls(mine, b, in_range, w);
}

// Each wall's whole number density into fluid_density: its wall-wall part plus the fluid part
// the threads summed, and the sums cleared (call inside the parallel region after the walk:
// every thread, with its WallSums).
inline void finish_wall_densities(NlistState& s, WallSums& mine, int thread, int threads) {
  const auto [first, last] = nlist_wall_sums::flush_wall_sums(s, mine, thread, threads);
  const std::size_t stride = static_cast<std::size_t>(s.walls());
  const int walls = s.walls();
  // Walls no fluid reached: their wall-wall part alone.
#pragma omp for schedule(static) nowait
  for (int k = 0; k < walls; ++k)
    if (k < first || k > last) s.fluid_density[k] = s.wall_density_sorted[k];
  // 8 walls a step; an integer below 2^52 becomes a double exactly by the 2^52 trick (AVX-512F
  // has no 64-bit conversion), a larger one (never in a sane state) one lane at a time.
  const int span_groups = last < first ? 0 : (last - first) / 8 + 1;
  const __m512i magic = _mm512_set1_epi64(0x4330000000000000LL);  // the bits of 2^52
#pragma omp for schedule(static)
  for (int q = 0; q < span_groups; ++q) {
    const int k = first + 8 * q;
    const __mmask8 lanes = simd::tail_mask(last + 1 - k);
    __m512i sum = _mm512_setzero_si512();
    for (int t = 0; t < threads; ++t) {
      long long* mine_t = s.wall_sum.data() + t * stride + k;
      sum = _mm512_add_epi64(sum, _mm512_maskz_loadu_epi64(lanes, mine_t));
      _mm512_mask_storeu_epi64(mine_t, lanes, _mm512_setzero_si512());
    }
    __m512d fluid_part =
        _mm512_sub_pd(_mm512_castsi512_pd(_mm512_or_si512(sum, magic)), _mm512_set1_pd(0x1p52));
    const __mmask8 large = _mm512_mask_cmpge_epu64_mask(lanes, sum, _mm512_set1_epi64(1LL << 52));
    if (large) {
      alignas(64) long long big[8];
      alignas(64) double as_double[8];
      _mm512_store_si512(big, sum);
      _mm512_store_pd(as_double, fluid_part);
      for (int lane = 0; lane < 8; ++lane)
        if ((large >> lane) & 1) as_double[lane] = static_cast<double>(big[lane]);
      fluid_part = _mm512_load_pd(as_double);
    }
    const __m512d n = _mm512_add_pd(_mm512_maskz_loadu_pd(lanes, s.wall_density_sorted.data() + k),
                                    _mm512_div_pd(fluid_part, _mm512_set1_pd(kWallSumScale)));
    _mm512_mask_storeu_pd(s.fluid_density.data() + k, lanes, n);
  }
}

// The fluid's groups over the tuning's schedule, each thread adding to its own wall sums:
// body(g, fluid lanes, sums) for each group holding fluid; then after() on every thread (it
// may hold work-shared loops) and the walls' whole densities.
template <class Body, class After>
inline void walk_fluid_summing_walls(NlistState& s, Body&& body, After&& after) {
  s.fluid_density.resize(s.size());
  size_wall_sums(s, omp_get_max_threads());
  prepare_claims(s, omp_get_max_threads());
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), thread = omp_get_thread_num();
    WallSums mine;
    attach_wall_sums(s, thread, mine);
    for_fluid_groups(s, [&](int g, __mmask8 fluid) { body(g, fluid, mine); });
#pragma omp barrier
    after();
    finish_wall_densities(s, mine, thread, threads);
  }
}

}  // namespace
}  // namespace mps::nlist_avx512
