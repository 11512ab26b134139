// nlist_avx512 neighbour list (in the table's relocate slot: the layout's per-step set-up):
// for every particle the sorted indices within re + skin, from the 9 contiguous rows of its 27
// buckets, 8 candidates a step, kept with compress stores. Built in parallel, each thread a
// contiguous range of particles, then joined.
#include <algorithm>
#include <cmath>
#include <omp.h>

#include "kernels/dry_walls.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

namespace {

void build_list(NlistState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size()), live = s.live;
  s.list_start.assign(n + 1, 0);
  s.dry.assign(n, 0);
  // Walls with no fluid in their 27 buckets need no list when the scene skips them.
  const auto wet = wet_buckets_if_skipping(p, live, s.type.data(), s.x.data(), s.y.data(), s.z.data(), 1);
  std::vector<std::vector<int>> parts;
  std::vector<int> offsets;
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    {
      parts.resize(threads);
      offsets.assign(threads + 1, 0);
    }
    const int lo = static_cast<int>(static_cast<long>(live) * t / threads);
    const int hi = static_cast<int>(static_cast<long>(live) * (t + 1) / threads);
    std::vector<int>& mine = parts[t];
    // Room for every candidate of a particle's 9 rows (plus a full register) before each
    // particle; the list is written through a raw pointer and trimmed at the end.
    std::size_t count = 0;
    auto room_for = [&](std::size_t more) {
      if (mine.size() < count + more + 16) mine.resize(std::max(2 * mine.size(), count + more + 16));
    };
    room_for(static_cast<std::size_t>(hi - lo) * 48);
    const int* start = s.bucket_start.data();
    const __m512d radius2 = _mm512_set1_pd(s.list_radius2);
    for (int k = lo; k < hi; ++k) {
      // A particle that became a ghost since the sort (a rebuild mid-step) has no list.
      const bool ghost = s.type[k] == kGhost;
      if (ghost || dry_wall(p, wet, s.type[k], s.x[k], s.y[k], s.z[k])) {
        s.dry[k] = !ghost;
        s.list_start[k + 1] = static_cast<int>(count);
        continue;
      }
      const int ix = bucket_coord(s.x[k], p.domain_min[0], p.bucket_edge_inv);
      const int iy = bucket_coord(s.y[k], p.domain_min[1], p.bucket_edge_inv);
      const int iz = bucket_coord(s.z[k], p.domain_min[2], p.bucket_edge_inv);
      const __m512d xi = _mm512_set1_pd(s.x[k]), yi = _mm512_set1_pd(s.y[k]), zi = _mm512_set1_pd(s.z[k]);
      const __m512i self = _mm512_set1_epi32(k), lanes = _mm512_set_epi32(0, 0, 0, 0, 0, 0, 0, 0, 7, 6, 5, 4, 3, 2, 1, 0);
      std::size_t candidates = 0;
      for (int jz = iz - 1; jz <= iz + 1; ++jz)
        for (int jy = iy - 1; jy <= iy + 1; ++jy) {
          const int b = jz * p.nbxy + jy * p.nbx + ix - 1;
          candidates += start[b + 3] - start[b];
        }
      room_for(candidates);
      int* out = mine.data() + count;
      for (int jz = iz - 1; jz <= iz + 1; ++jz)
        for (int jy = iy - 1; jy <= iy + 1; ++jy) {
          const int b = jz * p.nbxy + jy * p.nbx + ix - 1;
          const int first = start[b], end = start[b + 3];
          for (int j = first; j < end; j += 8) {
            const __mmask8 tail = simd::tail_mask(end - j);
            const __m512d dx = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.x.data() + j), xi);
            const __m512d dy = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.y.data() + j), yi);
            const __m512d dz = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.z.data() + j), zi);
            const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                             _mm512_mul_pd(dz, dz));
            const __m512i idx = _mm512_add_epi32(_mm512_set1_epi32(j), lanes);
            const __mmask8 near = _mm512_mask_cmp_pd_mask(tail, d2, radius2, _CMP_LT_OQ);
            const __mmask16 keep = _mm512_mask_cmpneq_epi32_mask(static_cast<__mmask16>(near), idx, self);
            // Compress in a register and store all 16 lanes (the room allows it): a compress
            // straight to memory is several times slower.
            _mm512_storeu_si512(out, _mm512_maskz_compress_epi32(keep, idx));
            out += __builtin_popcount(keep);
          }
        }
      count = static_cast<std::size_t>(out - mine.data());
      s.list_start[k + 1] = static_cast<int>(count);  // local end, made global below
    }
    mine.resize(count);
#pragma omp barrier
#pragma omp single
    {
      for (int q = 0; q < threads; ++q) offsets[q + 1] = offsets[q] + static_cast<int>(parts[q].size());
      s.list.resize(offsets[threads]);
    }
    std::copy(mine.begin(), mine.end(), s.list.begin() + offsets[t]);
    for (int k = lo; k < hi; ++k) s.list_start[k + 1] += offsets[t];
  }
  for (int k = live; k < n; ++k) s.list_start[k + 1] = s.list_start[live];
  s.x0.assign(s.x.begin(), s.x.end());
  s.y0.assign(s.y.begin(), s.y.end());
  s.z0.assign(s.z.begin(), s.z.end());
  s.moved = false;
  ++s.list_builds;
}

}  // namespace

void relocate(NlistState& s) { build_list(s); }

void ensure_list(NlistState& s) {
  if (!s.moved) return;
  s.moved = false;
  const int live = s.live;
  double worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (int k = 0; k < live; ++k) {
    if (s.type[k] != kFluid) continue;  // walls do not move; ghosts are far away on purpose
    const double dx = s.x[k] - s.x0[k], dy = s.y[k] - s.y0[k], dz = s.z[k] - s.z0[k];
    worst = std::max(worst, dx * dx + dy * dy + dz * dz);
  }
  // Both ends of a pair may have moved: the list is complete while 2 max|dx| < skin.
  if (4.0 * worst >= s.skin * s.skin) {
    build_list(s);
    ++s.list_rebuilds;
  }
}

}  // namespace mps::nlist_avx512
