// nlist_avx512 neighbour walks: the padded lists of 8 particles at a time, one lane each (no
// reduction across lanes, no loop exit per particle), indices loaded and coordinates gathered
// (the sorted layout keeps them close in memory).
// No type test: ghosts sit at +inf, so no distance to them is inside any radius. AVX-512
// translation units only.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "variants/common/avx512.hpp"
#include "variants/common/nlist_schedule.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {
namespace {

struct Block {
  __m256i idx;    // sorted indices of the 8 entries
  __mmask8 live;  // lanes holding an entry
  __m512d dx, dy, dz, dist2;
};

inline __m512d gather(const Block& b, __mmask8 m, const double* a) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, b.idx, a, 8);
}

// The particles of group g (8g .. 8g + 7, one lane each) that a kernel works for: non-ghosts
// (all = true) or fluid only, within the live range.
inline __mmask8 group_targets(const NlistState& s, int g, bool all) {
  const int k0 = 8 * g;
  const __mmask16 tail = static_cast<__mmask16>(simd::tail_mask(s.live - k0));
  const __m512i type = _mm512_maskz_loadu_epi32(tail, s.type.data() + k0);
  const __mmask16 m = all ? _mm512_mask_cmpneq_epi32_mask(tail, type, _mm512_set1_epi32(kGhost))
                          : _mm512_mask_cmpeq_epi32_mask(tail, type, _mm512_set1_epi32(kFluid));
  return static_cast<__mmask8>(m);
}

// The lanes of `present` whose pressure is computed: all but the dry walls (see dry_walls.hpp).
inline __mmask8 without_dry_walls(const NlistState& s, int g, __mmask8 present) {
  __mmask8 wet = present;
  for (int lane = 0; lane < 8; ++lane)
    if (((present >> lane) & 1) && s.dry[8 * g + lane]) wet &= static_cast<__mmask8>(~(1u << lane));
  return wet;
}

using nlist_schedule::claim_chunks;
using nlist_schedule::first_fluid_group;
using nlist_schedule::for_groups;
using nlist_schedule::my_part;
using nlist_schedule::prepare_claims;
using nlist_schedule::shares_apply;

// Walks the padded lists of group g, one slot (8 lanes, 8 particles) at a time: the lanes in
// `targets` whose slot holds a neighbour (not the padding) are live; coordinates gathered.
template <class F>
inline void for_each_slot(const NlistState& s, int g, __mmask8 targets, F&& f) {
  const int k0 = 8 * g;
  const __m512d xi = _mm512_maskz_loadu_pd(targets, s.x.data() + k0);
  const __m512d yi = _mm512_maskz_loadu_pd(targets, s.y.data() + k0);
  const __m512d zi = _mm512_maskz_loadu_pd(targets, s.z.data() + k0);
  const __m512i self = _mm512_add_epi32(_mm512_set1_epi32(k0), _mm512_set_epi32(0, 0, 0, 0, 0, 0, 0, 0, 7, 6, 5, 4, 3, 2, 1, 0));
  const __m512d floor2 = _mm512_set1_pd(s.params.min_dist2);
  const int* slot = s.ell.data() + s.ell_offset[g];
  const __mmask8 lanes = targets & s.lane_mask;
  // Local copies: a body's whole-register stores may alias anything, and would force reloads.
  const double *const x = s.x.data(), *const y = s.y.data(), *const z = s.z.data();
  for (int t = 0, slots = s.ell_length[g]; t < slots; ++t, slot += 8) {
    Block b;
    b.idx = _mm256_load_si256(reinterpret_cast<const __m256i*>(slot));
    b.live = static_cast<__mmask8>(_mm512_mask_cmpneq_epi32_mask(lanes, _mm512_castsi256_si512(b.idx), self));
    b.dx = _mm512_sub_pd(gather(b, b.live, x), xi);
    b.dy = _mm512_sub_pd(gather(b, b.live, y), yi);
    b.dz = _mm512_sub_pd(gather(b, b.live, z), zi);
    b.dist2 = simd::separation2(b.dx, b.dy, b.dz, floor2);
    f(b);
  }
}

// outside_domain lane by lane: the lanes of m whose point lies outside the domain box (NaN
// counts as outside).
inline __mmask8 outside_domain_lanes(const Params& p, __mmask8 m, __m512d x, __m512d y, __m512d z) {
  const __m512d* axes[3] = {&x, &y, &z};
  __mmask8 inside = m;
  for (int a = 0; a < 3; ++a) {
    inside = _mm512_mask_cmp_pd_mask(inside, *axes[a], _mm512_set1_pd(p.domain_max[a]), _CMP_LE_OQ);
    inside = _mm512_mask_cmp_pd_mask(inside, *axes[a], _mm512_set1_pd(p.domain_min[a]), _CMP_GE_OQ);
  }
  return static_cast<__mmask8>(m & ~inside);
}

// bucket_of lane by lane (inside the domain the truncation is a floor).
inline __m256i bucket_of_lanes(const Params& p, __m512d x, __m512d y, __m512d z) {
  const __m512d inv_edge = _mm512_set1_pd(p.bucket_edge_inv);
  const auto coord = [&](__m512d v, int a) {
    const __m256i c = _mm512_cvttpd_epi32(_mm512_mul_pd(_mm512_sub_pd(v, _mm512_set1_pd(p.domain_min[a])), inv_edge));
    return _mm256_add_epi32(c, _mm256_set1_epi32(1));
  };
  return _mm256_add_epi32(_mm256_add_epi32(_mm256_mullo_epi32(coord(z, 2), _mm256_set1_epi32(p.nbxy)),
                                           _mm256_mullo_epi32(coord(y, 1), _mm256_set1_epi32(p.nbx))),
                          coord(x, 0));
}

// The walls' fluid densities from the fluid's walk (NlistState::walls_from_fluid_walk), added
// as integers in units of 2^-48 (each weight rounded once, by at most 2^-49 = 1.8e-15, about
// 1e-16 of n0: the size of fp64's own rounding of such sums), so a wall's sum does not depend
// on which thread or in what order its pairs come. A thread's sum for one wall overflows only
// past 2^15 (2,000 n0, far beyond any state the guard lets run). The walk
// only appends (wall, weight) to a small buffer with compress stores; the buffer is added to
// the sums when full and after the walk, away from the gathers (scattered adds among them cost
// several times more). The sums stay zero between walks: each thread notes the span of walls
// it touched, and the finish reads and clears only that.
struct WallSums {
  static constexpr int kCapacity = 512;
  long long* sum;
  int walls;  // NlistState::walls(), kept here: the walk's stores may alias the state
  int first = std::numeric_limits<int>::max(), last = -1;  // the walls touched
  int count = 0;
  alignas(64) int wall[kCapacity + 16];
  alignas(64) double scaled[kCapacity + 8];

  void flush() {
    for (int i = 0; i < count; ++i) {
      const int k = wall[i];
      sum[k] += _mm_cvtsd_si64(_mm_load_sd(scaled + i));  // rounds to nearest
      first = std::min(first, k), last = std::max(last, k);
    }
    count = 0;
  }
};
constexpr double kWallSumScale = 0x1p48;

// Room for `threads` threads' arrays (before the parallel region; new room is zero).
inline void size_wall_sums(NlistState& s, int threads) {
  const std::size_t need = static_cast<std::size_t>(threads) * s.walls();
  if (s.wall_sum.size() < need) s.wall_sum.resize(need, 0);
  s.wall_sum_span.resize(2 * threads);
}

// Points a thread's WallSums at its array (inside the parallel region).
inline void attach_wall_sums(NlistState& s, int thread, WallSums& mine) {
  mine.sum = s.wall_sum.data() + thread * static_cast<std::size_t>(s.walls());
  mine.walls = s.walls();
}

// Appends the in-range weights w of slot b whose neighbour is a wall.
inline void add_to_walls(WallSums& mine, const Block& b, __mmask8 in_range, __m512d w) {
  const __m512i idx = _mm512_zextsi256_si512(b.idx);
  const __mmask16 to_walls = _mm512_mask_cmplt_epi32_mask(in_range, idx, _mm512_set1_epi32(mine.walls));
  if (!to_walls) return;
  // Compress in registers and store whole registers (the room allows it).
  _mm512_storeu_si512(mine.wall + mine.count, _mm512_maskz_compress_epi32(to_walls, idx));
  _mm512_storeu_pd(mine.scaled + mine.count,
                   _mm512_maskz_compress_pd(static_cast<__mmask8>(to_walls), _mm512_mul_pd(w, _mm512_set1_pd(kWallSumScale))));
  mine.count += __builtin_popcount(to_walls);
  if (mine.count > WallSums::kCapacity - 8) mine.flush();
}

// One slot's number-density terms: into ni for the lanes' particles, and to their walls.
inline void add_number_density(WallSums& mine, const Block& b, __m512d re, __m512d re2, __m512d& ni) {
  const __mmask8 in_range = simd::below(b.live, b.dist2, re2);
  const __m512d w = simd::weight_from_inverse(in_range, simd::inverse_distance(b.dist2), re);
  ni = _mm512_mask_add_pd(ni, in_range, ni, w);
  add_to_walls(mine, b, in_range, w);
}

// Each wall's whole number density into fluid_density: its wall-wall part plus the fluid part
// the threads summed, and the sums cleared (call inside the parallel region after the walk:
// every thread, with its WallSums).
inline void finish_wall_densities(NlistState& s, WallSums& mine, int thread, int threads) {
  mine.flush();
  s.wall_sum_span[2 * thread] = mine.first, s.wall_sum_span[2 * thread + 1] = mine.last;
#pragma omp barrier
  int first = std::numeric_limits<int>::max(), last = -1;
  for (int t = 0; t < threads; ++t)
    first = std::min(first, s.wall_sum_span[2 * t]), last = std::max(last, s.wall_sum_span[2 * t + 1]);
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
    __m512d fluid_part = _mm512_sub_pd(_mm512_castsi512_pd(_mm512_or_si512(sum, magic)), _mm512_set1_pd(0x1p52));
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

inline void leave(NlistState& s, int k);

// How far fluid particle k is from where its list was built.
inline double moved_since_list(const NlistState& s, int k) {
  const double dx = s.x[k] - s.x0[k], dy = s.y[k] - s.y0[k], dz = s.z[k] - s.z0[k];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// update1's move (UpPcl1) of the `fluid` lanes of the 8 particles from k: u += (a + g) dt;
// x += u dt; a = 0, the reference's operations (kernels/reference.cpp) lane by lane in the same
// order, so the same bits; those that leave the domain become ghosts.
inline void provisional_move_lanes(NlistState& s, int k, __mmask8 fluid) {
  const Params& p = s.params;
  const __m512d dt = _mm512_set1_pd(p.dt), zero = _mm512_setzero_pd();
  double* const velocity[3] = {s.u.data() + k, s.v.data() + k, s.w.data() + k};
  double* const position[3] = {s.x.data() + k, s.y.data() + k, s.z.data() + k};
  double* const acceleration[3] = {s.ax.data() + k, s.ay.data() + k, s.az.data() + k};
  __m512d moved[3];
  for (int a = 0; a < 3; ++a) {
    const __m512d gained = _mm512_mul_pd(_mm512_add_pd(_mm512_maskz_loadu_pd(fluid, acceleration[a]),
                                                       _mm512_set1_pd(p.gravity[a])),
                                         dt);
    const __m512d u = _mm512_add_pd(_mm512_maskz_loadu_pd(fluid, velocity[a]), gained);
    moved[a] = _mm512_add_pd(_mm512_maskz_loadu_pd(fluid, position[a]), _mm512_mul_pd(u, dt));
    _mm512_mask_storeu_pd(velocity[a], fluid, u);
    _mm512_mask_storeu_pd(position[a], fluid, moved[a]);
    _mm512_mask_storeu_pd(acceleration[a], fluid, zero);
  }
  for (__mmask8 leaving = outside_domain_lanes(p, fluid, moved[0], moved[1], moved[2]); leaving;
       leaving &= static_cast<__mmask8>(leaving - 1))
    leave(s, k + __builtin_ctz(leaving));
}

// The fluid's groups over the tuning's schedule, each thread adding to its own wall sums:
// body(g, fluid lanes, sums) for each group holding fluid; then after() on every thread (it
// may hold work-shared loops) and the walls' whole densities.
template <class Body, class After>
inline void walk_fluid_summing_walls(NlistState& s, Body&& body, After&& after) {
  const int groups = (s.live + 7) / 8;
  s.fluid_density.resize(s.size());
  size_wall_sums(s, omp_get_max_threads());
  prepare_claims(s, omp_get_max_threads());
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), thread = omp_get_thread_num();
    WallSums mine;
    attach_wall_sums(s, thread, mine);
    for_groups(s, first_fluid_group(s), groups, [&](int g) {
      const __mmask8 fluid = group_targets(s, g, false);
      if (fluid) body(g, fluid, mine);
    });
#pragma omp barrier
    after();
    finish_wall_densities(s, mine, thread, threads);
  }
}

// On leaving the domain: a ghost at rest, its position kept in left_at, its coordinates far
// away for the neighbour loops.
inline void leave(NlistState& s, int k) {
  s.type[k] = kGhost;
  s.left_at[s.id[k]] = {s.x[k], s.y[k], s.z[k]};
  s.x[k] = s.y[k] = s.z[k] = NlistState::kFarAway;
  s.p[k] = s.u[k] = s.v[k] = s.w[k] = 0.0;
}

}  // namespace
}  // namespace mps::nlist_avx512
