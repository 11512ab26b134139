// nlist_avx512 bucket build (in a run, at the first step only: update1 sorts after moving the
// fluid, see sort_by_bucket's callers): a stable counting sort of the state by (kind, bucket): the
// walls in bucket order, then the fluid in bucket order, then the ghosts, so each bucket of a kind,
// and each row of 3 neighbouring buckets, is one contiguous range. Walls never move: after the
// first sort they keep their places and only the fluid and the ghosts after them are sorted. Every
// part runs in parallel: per-thread histograms over contiguous ranges of particles, a two-level
// scan over (bucket, thread), the scatter, then every array permuted in one parallel region (the
// accelerations only when some bit of them is set: at a step's start they are all +0), the
// coordinates copied back with the list build's float and reference copies alongside.
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "kernels/phase.hpp"
#include "variants/common/nlist_sort.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/list_walk.hpp"
#include "variants/nlist_avx512/moves.hpp"

namespace mps::nlist_avx512 {

void bucket(NlistState& s) {
  nlist_sort::sort_unless_set_up(s, [&] { sort_by_bucket(s); });
}

void sort_by_bucket(NlistState& s, bool move_fluid) {
  const Phase phase(Kernel::sort);
  s.fluid_density_ready = false;  // by sorted index
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const nlist_sort::SortRange range = nlist_sort::sort_range(s);
  const int first = range.first, key0 = range.key0, keys = range.keys;
  // count[t * keys + key]: thread t's particles in a key, then its offsets (one flat array: a
  // vector of vectors would instantiate weak library code in this AVX-512 object).
  std::vector<int> count;
  std::vector<int> start(keys + 1, 0), block_total, lowest, highest;
  // Accelerations are all +0 at a step's start (update2 clears them): then they need no moving.
  std::vector<unsigned char> accelerations;
  bool move_accelerations = true;
  nlist_sort::size_scratch(s, n);
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    {
      count.assign(static_cast<std::size_t>(threads) * keys, 0);
      block_total.assign(threads + 1, 0);
      accelerations.assign(threads, 0);
      lowest.assign(threads, keys), highest.assign(threads, -1);
    }
    // Each thread a contiguous range of particles (of destinations when permuting): under the
    // affinity schedule its share from the last list build (particles barely move in a step).
    const auto [lo, hi] = my_part(s, first, n, 8, t, threads);
    int* const mine = count.data() + static_cast<std::size_t>(t) * keys;
    // 8 particles at a time: the move (provisional_move_lanes), each key (a wall's
    // bucket, the fluid's after the walls', the ghosts' last), then the counts one by one.
    __m512i bits = _mm512_setzero_si512();  // the accelerations' bits: -0 and NaN count
    // The lowest and highest key of a non-ghost: the scan covers only the keys between (and
    // the ghosts').
    __m512i key_min = _mm512_set1_epi32(keys), key_max = _mm512_set1_epi32(-1);
    alignas(64) int lane_key[16];
    for (int k = lo; k < hi; k += 8) {
      const __mmask8 m = simd::tail_mask(hi - k);
      const __mmask16 m16 = m;
      const auto lanes_of = [&](int type) {
        return static_cast<__mmask8>(_mm512_mask_cmpeq_epi32_mask(
            m16, _mm512_maskz_loadu_epi32(m16, s.type.data() + k), _mm512_set1_epi32(type)));
      };
      if (move_fluid)
        if (const __mmask8 fluid = lanes_of(kFluid)) provisional_move_lanes(s, k, fluid);
      const __mmask8 wall = lanes_of(kWall), ghost = lanes_of(kGhost);  // after any leave
      const __m512i bucket = _mm512_zextsi256_si512(bucket_of_lanes(
          p, _mm512_maskz_loadu_pd(m, s.x.data() + k), _mm512_maskz_loadu_pd(m, s.y.data() + k),
          _mm512_maskz_loadu_pd(m, s.z.data() + k)));
      __m512i key = _mm512_mask_add_epi32(bucket, static_cast<__mmask16>(m & ~wall), bucket,
                                          _mm512_set1_epi32(p.buckets));
      key = _mm512_mask_mov_epi32(key, ghost, _mm512_set1_epi32(2 * p.buckets));
      key = _mm512_sub_epi32(key, _mm512_set1_epi32(key0));
      _mm512_mask_storeu_epi32(s.key.data() + k, m16, key);
      const __mmask16 placed = static_cast<__mmask16>(m & ~ghost);
      key_min = _mm512_mask_min_epi32(key_min, placed, key_min, key);
      key_max = _mm512_mask_max_epi32(key_max, placed, key_max, key);
      // Counted a run of equal keys at a time (the particles come sorted from the last step):
      // one increment per run, not a chain of increments of one count.
      _mm512_store_si512(lane_key, key);
      const __mmask16 next_differs =
          _mm512_mask_cmpneq_epi32_mask(static_cast<__mmask16>(m >> 1), key,
                                        _mm512_alignr_epi32(key, key, 1));  // lane l vs l + 1
      unsigned run_ends = (next_differs & 0x7Fu) | (1u << (std::min(8, hi - k) - 1));
      for (int from = 0; run_ends; run_ends &= run_ends - 1) {
        const int end = __builtin_ctz(run_ends);
        mine[lane_key[end]] += end + 1 - from;
        from = end + 1;
      }
      for (const double* a : {s.ax.data(), s.ay.data(), s.az.data()})
        bits = _mm512_or_si512(bits, _mm512_castpd_si512(_mm512_maskz_loadu_pd(m, a + k)));
    }
    accelerations[t] = _mm512_test_epi64_mask(bits, bits) != 0;
    {
      alignas(64) int lane_min[16], lane_max[16];
      _mm512_store_si512(lane_min, key_min), _mm512_store_si512(lane_max, key_max);
      lowest[t] = *std::min_element(lane_min, lane_min + 8);
      highest[t] = *std::max_element(lane_max, lane_max + 8);
    }
#pragma omp barrier
#pragma omp single
    move_accelerations =
        std::find(accelerations.begin(), accelerations.end(), 1) != accelerations.end();
    // The keys scanned: [low, high] then the ghosts' (keys - 1), `span` of them; no particle has
    // any other key.
    const int low = *std::min_element(lowest.begin(), lowest.end());
    const int high = *std::max_element(highest.begin(), highest.end());
    const int span = std::max(high - low + 1, 0) + 1;
    const auto key_at = [&](int v) { return v < span - 1 ? low + v : keys - 1; };
    // Scan over (key, thread) in key-major order, each thread a range of keys: its local sums
    // first, then the offsets of the earlier ranges.
    const int key_lo = static_cast<int>(static_cast<long>(span) * t / threads);
    const int key_hi = static_cast<int>(static_cast<long>(span) * (t + 1) / threads);
    int running = 0;
    for (int v = key_lo; v < key_hi; ++v)
      for (int q = 0; q < threads; ++q)
        running += count[static_cast<std::size_t>(q) * keys + key_at(v)];
    block_total[t + 1] = running;
#pragma omp barrier
    int offset = first;
    for (int q = 0; q < t; ++q) offset += block_total[q + 1];
    for (int v = key_lo; v < key_hi; ++v)
      offset = nlist_sort::place_key(count, start, keys, threads, key_at(v), offset);
    if (t == threads - 1) start[keys] = n;
#pragma omp barrier
    for (int k = lo; k < hi; ++k) s.order[mine[s.key[k]]++] = k;
      // The empty buckets outside the scanned keys start where the next scanned key does.
#pragma omp for schedule(static) nowait
    for (int b = 0; b < std::min(low, keys - 1); ++b) start[b] = first;
#pragma omp for schedule(static) nowait
    for (int b = std::max(high + 1, low); b < keys - 1; ++b) start[b] = start[keys - 1];
#pragma omp barrier
    // Every array in sorted order, each thread a contiguous range of destinations.
    nlist_sort::permute_to_scratch(s, move_accelerations, key0, lo, hi);
#pragma omp barrier
    nlist_sort::copy_back_from_scratch(s, move_accelerations, lo, hi);
  }
  nlist_sort::finish_sort(s, start, key0, keys);
}

}  // namespace mps::nlist_avx512
