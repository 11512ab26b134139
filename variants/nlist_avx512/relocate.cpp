// nlist_avx512 neighbour list (in the table's relocate slot: the layout's per-step set-up):
// for every particle the sorted indices within re + skin, from the 9 contiguous rows of its 27
// buckets. The distance test runs on 16 float lanes, on coordinates taken relative to the
// domain's corner in double before rounding, against a radius widened by the rounding bound,
// so the list holds every pair the fp64 test would keep (and a few more, which the kernels'
// fp64 cutoffs drop); kept with compress stores. Built in parallel straight into one buffer,
// each thread a contiguous range of particles in a region sized by its candidates. Mid-step,
// only the lists that can have missed a pair are rebuilt (ensure_list).
#include <algorithm>
#include <cmath>
#include <limits>
#include <omp.h>

#include "kernels/dry_walls.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

namespace {

constexpr std::size_t kOverrun = 16;  // each compress stores a whole register

// Float coordinates relative to the domain's corner (ghosts at +inf); for a full build also
// the positions the lists date from.
void refresh_float_coordinates(NlistState& s, bool full_build) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  s.xf.resize(n), s.yf.resize(n), s.zf.resize(n);
  if (full_build) s.x0.resize(n), s.y0.resize(n), s.z0.resize(n);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) {
    s.xf[k] = static_cast<float>(s.x[k] - p.domain_min[0]);
    s.yf[k] = static_cast<float>(s.y[k] - p.domain_min[1]);
    s.zf[k] = static_cast<float>(s.z[k] - p.domain_min[2]);
    if (full_build) s.x0[k] = s.x[k], s.y0[k] = s.y[k], s.z0[k] = s.z[k];
  }
}

// The list radius in float: each coordinate carries at most half an ulp of the domain's extent
// (doubled for particles just outside, about to leave), a difference at most one such ulp per
// axis, the float sums a few ulp of r^2; the radius is widened by twice both.
__m512 float_list_radius2(const NlistState& s) {
  const Params& p = s.params;
  const double extent = 2.0 * std::max({p.domain_max[0] - p.domain_min[0], p.domain_max[1] - p.domain_min[1],
                                        p.domain_max[2] - p.domain_min[2]});
  const float inf = std::numeric_limits<float>::infinity();
  const double ulp = std::nextafter(static_cast<float>(extent), inf) - static_cast<float>(extent);
  const double widened = (std::sqrt(s.list_radius2) + 2.0 * std::sqrt(3.0) * ulp) * (1.0 + 1e-6);
  return _mm512_set1_ps(std::nextafter(static_cast<float>(widened * widened), inf));
}

// The first bucket of k's rows (x offset -1) and k's bucket row and layer.
inline int row_origin(const Params& p, const NlistState& s, int k, int& iy, int& iz) {
  const int ix = bucket_coord(s.x[k], p.domain_min[0], p.bucket_edge_inv);
  iy = bucket_coord(s.y[k], p.domain_min[1], p.bucket_edge_inv);
  iz = bucket_coord(s.z[k], p.domain_min[2], p.bucket_edge_inv);
  return ix - 1;
}

// How long k's list can be: the candidates of its 9 rows.
inline std::size_t candidates(const NlistState& s, int k) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  int iy, iz;
  const int x0 = row_origin(p, s, k, iy, iz);
  std::size_t total = 0;
  for (int jz = iz - 1; jz <= iz + 1; ++jz)
    for (int jy = iy - 1; jy <= iy + 1; ++jy) {
      const int b = jz * p.nbxy + jy * p.nbx + x0;
      total += start[b + 3] - start[b];
    }
  return total;
}

// Writes k's list at out (room for candidates(k) + kOverrun) and returns its end.
inline int* write_list(const NlistState& s, __m512 radius2, int k, int* out) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  const __m512i lanes = _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  int iy, iz;
  const int x0 = row_origin(p, s, k, iy, iz);
  const __m512 xi = _mm512_set1_ps(s.xf[k]), yi = _mm512_set1_ps(s.yf[k]), zi = _mm512_set1_ps(s.zf[k]);
  const __m512i self = _mm512_set1_epi32(k);
  for (int jz = iz - 1; jz <= iz + 1; ++jz)
    for (int jy = iy - 1; jy <= iy + 1; ++jy) {
      const int b = jz * p.nbxy + jy * p.nbx + x0;
      const int first = start[b], end = start[b + 3];
      for (int j = first; j < end; j += 16) {
        const int left = end - j;
        const __mmask16 tail = left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1);
        const __m512 dx = _mm512_sub_ps(_mm512_maskz_loadu_ps(tail, s.xf.data() + j), xi);
        const __m512 dy = _mm512_sub_ps(_mm512_maskz_loadu_ps(tail, s.yf.data() + j), yi);
        const __m512 dz = _mm512_sub_ps(_mm512_maskz_loadu_ps(tail, s.zf.data() + j), zi);
        const __m512 d2 =
            _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy)), _mm512_mul_ps(dz, dz));
        const __m512i idx = _mm512_add_epi32(_mm512_set1_epi32(j), lanes);
        const __mmask16 near = _mm512_mask_cmp_ps_mask(tail, d2, radius2, _CMP_LT_OQ);
        const __mmask16 keep = _mm512_mask_cmpneq_epi32_mask(near, idx, self);
        // Compress in a register and store all 16 lanes (the room allows it): a compress
        // straight to memory is several times slower.
        _mm512_storeu_si512(out, _mm512_maskz_compress_epi32(keep, idx));
        out += __builtin_popcount(keep);
      }
    }
  return out;
}

// The lists of every particle in bucket b at once, right after the sort (each still lies in
// the bucket it was sorted into): one load of 16 candidates serves all of them, and the loop
// exits that mispredict are paid once per bucket, not once per particle. members[q]'s list
// goes to outs[q] (room for the bucket's candidates + kOverrun each), advanced past its end.
inline void write_bucket_lists(const NlistState& s, __m512 radius2, int b, const int* members, int m,
                               int** outs) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  const __m512i lanes = _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy) {
      const int row = b + dz * p.nbxy + dy * p.nbx - 1;
      const int first = start[row], end = start[row + 3];
      for (int j = first; j < end; j += 16) {
        const int left = end - j;
        const __mmask16 tail = left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1);
        const __m512 xj = _mm512_maskz_loadu_ps(tail, s.xf.data() + j);
        const __m512 yj = _mm512_maskz_loadu_ps(tail, s.yf.data() + j);
        const __m512 zj = _mm512_maskz_loadu_ps(tail, s.zf.data() + j);
        const __m512i idx = _mm512_add_epi32(_mm512_set1_epi32(j), lanes);
        for (int q = 0; q < m; ++q) {
          const int k = members[q];
          const __m512 dx = _mm512_sub_ps(xj, _mm512_set1_ps(s.xf[k]));
          const __m512 dy2 = _mm512_sub_ps(yj, _mm512_set1_ps(s.yf[k]));
          const __m512 dz2 = _mm512_sub_ps(zj, _mm512_set1_ps(s.zf[k]));
          // Fused multiply-adds: this test only has to keep a superset (the radius is widened).
          const __m512 d2 = _mm512_fmadd_ps(dz2, dz2, _mm512_fmadd_ps(dy2, dy2, _mm512_mul_ps(dx, dx)));
          const __mmask16 near = _mm512_mask_cmp_ps_mask(tail, d2, radius2, _CMP_LT_OQ);
          const __mmask16 keep = _mm512_mask_cmpneq_epi32_mask(near, idx, _mm512_set1_epi32(k));
          _mm512_storeu_si512(outs[q], _mm512_maskz_compress_epi32(keep, idx));
          outs[q] += __builtin_popcount(keep);
        }
      }
    }
}

// Candidates of bucket b's 9 rows.
inline std::size_t bucket_candidates(const NlistState& s, int b) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  std::size_t total = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy) {
      const int row = b + dz * p.nbxy + dy * p.nbx - 1;
      total += start[row + 3] - start[row];
    }
  return total;
}

// After particles moved (a full rebuild mid-step): each particle's list from the buckets
// around where it is now, each thread a contiguous range of particles.
void build_each_list(NlistState& s, const std::vector<unsigned char>& wet, __m512 radius2) {
  const Params& p = s.params;
  const int live = s.live;
  std::vector<std::size_t> region;
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    region.assign(threads + 1, 0);
    const int lo = static_cast<int>(static_cast<long>(live) * t / threads);
    const int hi = static_cast<int>(static_cast<long>(live) * (t + 1) / threads);
    std::size_t room = kOverrun;
    for (int k = lo; k < hi; ++k)
      if (s.type[k] != kGhost) room += candidates(s, k);
    region[t + 1] = room;
#pragma omp barrier
#pragma omp single
    {
      for (int q = 0; q < threads; ++q) region[q + 1] += region[q];
      if (s.list.size() < region[threads]) s.list.resize(region[threads] + region[threads] / 4);
    }
    int* const base = s.list.data();
    int* out = base + region[t];
    for (int k = lo; k < hi; ++k) {
      const int begin = static_cast<int>(out - base);
      s.list_begin[k] = s.list_end[k] = begin;
      // A particle that became a ghost since the sort (a rebuild mid-step) has no list.
      const bool ghost = s.type[k] == kGhost;
      s.dry[k] = !ghost && dry_wall(p, wet, s.type[k], s.x[k], s.y[k], s.z[k]);
      if (ghost || s.dry[k]) continue;
      out = write_list(s, radius2, k, out);
      s.list_end[k] = static_cast<int>(out - base);
    }
  }
  s.list_used = region.back();
}

// Right after the sort: every list, bucket by bucket, each thread the buckets whose first
// particle falls in its share of the particles.
void build_sorted_lists(NlistState& s, const std::vector<unsigned char>& wet, __m512 radius2) {
  const Params& p = s.params;
  const int live = s.live;
  const int* start = s.bucket_start.data();
  std::vector<std::size_t> region;
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    region.assign(threads + 1, 0);
    const int lo = static_cast<int>(static_cast<long>(live) * t / threads);
    const int hi = static_cast<int>(static_cast<long>(live) * (t + 1) / threads);
    const int b_lo = static_cast<int>(std::lower_bound(start, start + p.buckets, lo) - start);
    const int b_hi = t == threads - 1 ? p.buckets : static_cast<int>(std::lower_bound(start, start + p.buckets, hi) - start);
    std::size_t room = 0;
    for (int b = b_lo; b < b_hi; ++b)
      if (start[b + 1] > start[b]) room += (start[b + 1] - start[b]) * (bucket_candidates(s, b) + kOverrun);
    region[t + 1] = room;
#pragma omp barrier
#pragma omp single
    {
      for (int q = 0; q < threads; ++q) region[q + 1] += region[q];
      if (s.list.size() < region[threads]) s.list.resize(region[threads] + region[threads] / 4);
    }
    int* const base = s.list.data();
    int* out = base + region[t];
    // Each bucket's lists go to a small scratch first (it stays in cache), then are copied end
    // to end into the list, so the list's pages are written densely.
    std::vector<int> members;
    std::vector<int*> outs;
    AlignedVector<int> scratch;
    for (int b = b_lo; b < b_hi; ++b) {
      if (start[b + 1] == start[b]) continue;
      const std::size_t room_each = bucket_candidates(s, b) + kOverrun;
      const std::size_t size = static_cast<std::size_t>(start[b + 1] - start[b]);
      members.clear();
      outs.clear();
      if (scratch.size() < size * room_each) scratch.resize(2 * size * room_each);
      for (int k = start[b]; k < start[b + 1]; ++k) {
        s.dry[k] = dry_wall(p, wet, s.type[k], s.x[k], s.y[k], s.z[k]);
        if (s.dry[k]) continue;
        outs.push_back(scratch.data() + members.size() * room_each);
        members.push_back(k);
      }
      write_bucket_lists(s, radius2, b, members.data(), static_cast<int>(members.size()), outs.data());
      std::size_t q = 0;
      for (int k = start[b]; k < start[b + 1]; ++k) {
        s.list_begin[k] = static_cast<int>(out - base);
        if (q < members.size() && members[q] == k) {
          const int* from = scratch.data() + q * room_each;
          out = std::copy(from, static_cast<const int*>(outs[q]), out);
          ++q;
        }
        s.list_end[k] = static_cast<int>(out - base);
      }
    }
  }
  s.list_used = region.back();
}

// r[l] holds 8 values of lane l; afterwards r[t] holds value t of every lane.
inline void transpose8x8(__m256i (&r)[8]) {
  __m256i t[8], u[8];
  for (int i = 0; i < 8; i += 2) {
    t[i] = _mm256_unpacklo_epi32(r[i], r[i + 1]);
    t[i + 1] = _mm256_unpackhi_epi32(r[i], r[i + 1]);
  }
  for (int i = 0; i < 8; i += 4) {
    u[i] = _mm256_unpacklo_epi64(t[i], t[i + 2]);
    u[i + 1] = _mm256_unpackhi_epi64(t[i], t[i + 2]);
    u[i + 2] = _mm256_unpacklo_epi64(t[i + 1], t[i + 3]);
    u[i + 3] = _mm256_unpackhi_epi64(t[i + 1], t[i + 3]);
  }
  for (int i = 0; i < 4; ++i) {
    r[i] = _mm256_permute2x128_si256(u[i], u[i + 4], 0x20);
    r[i + 4] = _mm256_permute2x128_si256(u[i], u[i + 4], 0x31);
  }
}

// Pads the lists of the given groups (ascending) into the ELLPACK layout, after ell_used.
void pad_groups(NlistState& s, const std::vector<int>& groups) {
  const int live = s.live, m = static_cast<int>(groups.size());
  const int* begin = s.list_begin.data();
  const int* end = s.list_end.data();
#pragma omp parallel for schedule(static)
  for (int q = 0; q < m; ++q) {
    const int g = groups[q];
    int longest = 0;
    for (int k = 8 * g; k < std::min(8 * g + 8, live); ++k) longest = std::max(longest, end[k] - begin[k]);
    s.ell_length[g] = longest;
  }
  std::size_t at = s.ell_used;
  for (int q = 0; q < m; ++q) {
    s.ell_offset[groups[q]] = static_cast<int>(at);
    at += 8 * static_cast<std::size_t>(s.ell_length[groups[q]]);
  }
  if (s.ell.size() < at) s.ell.resize(at + at / 4);
  const int* list = s.list.data();
#pragma omp parallel for schedule(static)
  for (int q = 0; q < m; ++q) {
    const int g = groups[q], slots = s.ell_length[g];
    int* out = s.ell.data() + s.ell_offset[g];
    const int* from[8];
    int len[8];
    for (int lane = 0; lane < 8; ++lane) {
      const int k = 8 * g + lane;
      len[lane] = k < live ? end[k] - begin[k] : 0;
      from[lane] = k < live ? list + begin[k] : list;
    }
    // 8 slots at a time: each lane's next 8 entries (padded with its own index), transposed
    // in registers so each slot's 8 lanes are stored together.
    for (int t0 = 0; t0 < slots; t0 += 8) {
      __m256i r[8];
      for (int lane = 0; lane < 8; ++lane) {
        const int have = std::clamp(len[lane] - t0, 0, 8);
        r[lane] = _mm512_castsi512_si256(_mm512_mask_loadu_epi32(
            _mm512_set1_epi32(8 * g + lane), static_cast<__mmask16>((1u << have) - 1), from[lane] + t0));
      }
      transpose8x8(r);
      for (int t = 0; t < std::min(8, slots - t0); ++t)
        _mm256_store_si256(reinterpret_cast<__m256i*>(out + 8 * (t0 + t)), r[t]);
    }
  }
  s.ell_used = at;
}

void pad_all(NlistState& s) {
  const int groups = (s.live + 7) / 8;
  s.ell_offset.assign(groups, 0);
  s.ell_length.assign(groups, 0);
  s.ell_used = 0;
  std::vector<int> all(groups);
  for (int g = 0; g < groups; ++g) all[g] = g;
  pad_groups(s, all);
}

// sorted_now: positions are those of the last sort (every particle in the bucket it was
// sorted into), so the bucket-by-bucket build applies.
void build_list(NlistState& s, bool sorted_now) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size()), live = s.live;
  // The builders write every live particle's entries; the ghosts have none.
  s.list_begin.resize(n), s.list_end.resize(n), s.dry.resize(n);
  for (int k = live; k < n; ++k) s.list_begin[k] = s.list_end[k] = 0, s.dry[k] = 0;
  // Walls with no fluid in their 27 buckets need no list when the scene skips them.
  const auto wet = wet_buckets_if_skipping(p, live, s.type.data(), s.x.data(), s.y.data(), s.z.data(), 1);
  refresh_float_coordinates(s, true);
  const __m512 radius2 = float_list_radius2(s);
  if (sorted_now)
    build_sorted_lists(s, wet, radius2);
  else
    build_each_list(s, wet, radius2);
  pad_all(s);
  s.moved = false;
  s.relisted_since_build = false;
  ++s.list_builds;
}

// New lists for the particles in `which`, appended after the buffer's used part.
void relist(NlistState& s, const std::vector<int>& which) {
  refresh_float_coordinates(s, false);
  const __m512 radius2 = float_list_radius2(s);
  const int m = static_cast<int>(which.size());
  std::vector<std::size_t> at(m + 1, s.list_used);
  for (int q = 0; q < m; ++q) at[q + 1] = at[q] + candidates(s, which[q]) + kOverrun;
  if (s.list.size() < at[m]) s.list.resize(at[m] + at[m] / 4);
  int* const base = s.list.data();
#pragma omp parallel for schedule(dynamic, 16)
  for (int q = 0; q < m; ++q) {
    const int k = which[q];
    s.list_begin[k] = static_cast<int>(at[q]);
    s.list_end[k] = static_cast<int>(write_list(s, radius2, k, base + at[q]) - base);
  }
  s.list_used = at[m];
  std::vector<int> groups;
  for (int k : which)
    if (groups.empty() || groups.back() != k / 8) groups.push_back(k / 8);
  pad_groups(s, groups);
}

}  // namespace

void relocate(NlistState& s) { build_list(s, true); }

void ensure_list(NlistState& s) {
  if (!s.moved) return;
  s.moved = false;
  // After a partial rebuild the lists date from two instants; any further move rebuilds all
  // (this happens only on output steps, whose pressure follows update2).
  if (s.relisted_since_build) {
    build_list(s, false);
    ++s.list_rebuilds;
    return;
  }
  const int live = s.live;
  s.moved_by.resize(live);
  double worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : worst)
  for (int k = 0; k < live; ++k) {
    double d = 0.0;  // walls do not move; ghosts are far away on purpose and have no list
    if (s.type[k] == kFluid) {
      const double dx = s.x[k] - s.x0[k], dy = s.y[k] - s.y0[k], dz = s.z[k] - s.z0[k];
      d = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
    s.moved_by[k] = d;
    worst = std::max(worst, d);
  }
  // A pair (i, j) missing from i's list was at least re + skin apart at the build; it can be
  // inside re now only if d_i + d_j > skin, so only when d_i + max d > skin. Every list is
  // complete while 2 max d < skin; past that, the lists with d_i + max d >= skin are rebuilt
  // (all of them once max d >= skin).
  if (2.0 * worst < s.skin) return;
  ++s.list_rebuilds;
  if (worst >= s.skin) {
    build_list(s, false);
    return;
  }
  std::vector<int> which;
  for (int k = 0; k < live; ++k)
    if (s.type[k] == kFluid && s.moved_by[k] + worst >= s.skin) which.push_back(k);
  relist(s, which);
  s.relisted_since_build = true;
  ++s.list_partial_rebuilds;
  s.particles_relisted += static_cast<long>(which.size());
}

}  // namespace mps::nlist_avx512
