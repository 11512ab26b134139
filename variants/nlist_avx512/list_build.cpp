// nlist_avx512 list build: for every fluid particle (and wall, in nlist_avx512_mixed) the
// sorted indices within re + skin (candidates.hpp), built bucket by bucket into a scratch that
// stays in cache, then transposed group by group straight into the padded lists the kernels
// read (padded_lists.hpp); contiguous ranges of groups, each in a region sized by their
// candidates, taken dynamically by the threads (under the affinity schedule each thread its
// share's chunks, the others' last ones stolen). Timed as the list_build phase.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/dry_walls.hpp"
#include "kernels/phase.hpp"
#include "variants/nlist_avx512/candidates.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/list_walk.hpp"
#include "variants/nlist_avx512/padded_lists.hpp"

namespace mps::nlist_avx512 {

namespace {

// Whether a particle of this kind can have a list (walls none when their density comes from
// the fluid's walk).
inline bool kind_has_lists(const NlistState& s, int type) {
  return type == kFluid || (type == kWall && !s.walls_from_fluid_walk);
}

// Whether lane k has a list: live, not a ghost (it may have left mid-step), not a dry wall.
inline bool needs_list(NlistState& s, const std::vector<unsigned char>& wet, int k) {
  if (k >= s.live) return false;
  const bool ghost = s.type[k] == kGhost;
  s.dry[k] = !ghost && dry_wall(s.params, wet, s.type[k], s.x[k], s.y[k], s.z[k]);
  return !ghost && !s.dry[k] && kind_has_lists(s, s.type[k]);
}

// Room for one lane of group g: the most candidates any of its particles has, plus the overrun.
inline std::size_t group_room(const NlistState& s, int g) {
  std::size_t most = 0;
  for (int k = 8 * g; k < std::min(8 * g + 8, s.live); ++k)
    if (kind_has_lists(s, s.type[k])) most = std::max(most, candidates(s, k));
  return most + kOverrun;
}

// The lists of group g into scratch (lane l at scratch + l room), each particle's from the
// buckets around where it is now (after particles moved); their lengths into len.
inline void build_group(NlistState& s, const std::vector<unsigned char>& wet, __m512 radius2, int g,
                        int* scratch, std::size_t room, CandidateRun& run, int (&len)[8]) {
  for (int lane = 0; lane < 8; ++lane) {
    const int k = 8 * g + lane;
    int* mine = scratch + lane * room;
    len[lane] =
        needs_list(s, wet, k) ? static_cast<int>(write_list(s, radius2, k, mine, run) - mine) : 0;
  }
}

// Scratch a thread keeps across the ranges of groups it builds.
struct RangeScratch {
  AlignedVector<int> rows;
  std::vector<int> lengths;
  CandidateRun run;
};

// The padded lists of groups [lo, hi), written from 8 room_before[lo] on. Right after the sort
// (sorted_now) they are built bucket by bucket into a ring of scratch rows (one per particle, a
// multiple of 8 rows, so a group's rows are contiguous), each group padded once its last
// particle is built; otherwise group by group, each particle from where it is now.
void build_range(NlistState& s, const std::vector<unsigned char>& wet, __m512 radius2,
                 bool sorted_now, const std::vector<std::size_t>& room_before, int lo, int hi,
                 RangeScratch& scratch) {
  const Params& p = s.params;
  const int live = s.live;
  const int* start = s.bucket_start.data();
  const int* key = s.sorted_key.data();
  const int k_lo = 8 * lo, k_hi = std::min(8 * hi, live);
  const bool by_bucket = sorted_now && k_lo < k_hi;
  const int key_first = by_bucket ? key[k_lo] : 0, key_last = by_bucket ? key[k_hi - 1] : -1;
  std::size_t widest = 0;
  for (int g = lo; g < hi; ++g) widest = std::max(widest, room_before[g + 1] - room_before[g]);
  int* const base = s.ell.data();
  std::size_t at = 8 * room_before[lo];
  int len[8];
  CandidateRun& run = scratch.run;
  if (!by_bucket) {
    if (scratch.rows.size() < 8 * widest) scratch.rows.resize(8 * widest);
    int* const rows = scratch.rows.data();
    for (int g = lo; g < hi; ++g) {
      build_group(s, wet, radius2, g, rows, widest, run, len);
      s.ell_offset[g] = static_cast<int>(at);
      at += 8 * static_cast<std::size_t>(pad_group(
                    s, g, len, [&](int k) { return rows + (k - 8 * g) * widest; }, base + at));
    }
    return;
  }
  int biggest = 0;
  for (int c = key_first; c <= key_last; ++c) biggest = std::max(biggest, start[c + 1] - start[c]);
  // A power of two (k % rows as a mask), at least a bucket and two groups.
  int rows = 16;
  while (rows < biggest + 16) rows *= 2;
  const int wrap = rows - 1;
  if (scratch.rows.size() < static_cast<std::size_t>(rows) * widest)
    scratch.rows.resize(static_cast<std::size_t>(rows) * widest);
  if (scratch.lengths.size() < static_cast<std::size_t>(rows)) scratch.lengths.resize(rows);
  int* const ring = scratch.rows.data();
  int* const lengths =
      scratch.lengths.data();  // every particle's is set before its group is padded
  const auto row = [&](int k) { return ring + static_cast<std::size_t>(k & wrap) * widest; };
  int members[512];
  int* outs[512];
  run.reserve(widest);  // a group's room is at least each of its lists' candidates
  int next_group = lo;
  for (int c = key_first; c <= key_last; ++c) {
    const int first = std::max(start[c], k_lo), end = std::min(start[c + 1], k_hi);
    const bool fluid = c >= p.buckets;
    if (first >= end) continue;
    bool collected = false;
    for (int k0 = first; k0 < end; k0 += 512) {  // a bucket of more than 512: in parts
      int m = 0;
      for (int k = k0; k < std::min(end, k0 + 512); ++k) {
        lengths[k & wrap] = 0;
        if (needs_list(s, wet, k)) members[m] = k, outs[m] = row(k), ++m;
      }
      if (m == 0) continue;
      if (!collected)
        collect_candidates(s, fluid ? c - p.buckets : c, fluid, run), collected = true;
      write_bucket_lists_from_run(s, radius2, run, members, m, outs);
      for (int q = 0; q < m; ++q)
        lengths[members[q] & wrap] = static_cast<int>(outs[q] - row(members[q]));
    }
    // Pad every group whose particles are all built.
    for (; next_group < hi && std::min(8 * next_group + 8, k_hi) <= end; ++next_group) {
      for (int lane = 0; lane < 8; ++lane) {
        const int k = 8 * next_group + lane;
        len[lane] = k < k_hi ? lengths[k & wrap] : 0;
      }
      s.ell_offset[next_group] = static_cast<int>(at);
      at += 8 * static_cast<std::size_t>(pad_group(s, next_group, len, row, base + at));
    }
  }
}

// Every group's padded lists, in contiguous ranges of groups of about equal work (by their
// rooms: a wall's list, from the fluid rows alone, is far cheaper than a fluid particle's),
// several a thread, taken dynamically: a thread slowed down (this step's lists, or the host)
// leaves its last ranges to the others. Under the affinity schedule the build cuts the shares
// every kernel keeps until the next build, and each thread builds its own share in chunks. Each
// range writes its own part of the padded lists, so ranges are independent. Where walls have no
// lists, the groups of walls only are skipped (their dry flags still set). The rooms are summed by
// a two-level scan, each thread over its own groups, in the same parallel region as the build.
void build_groups(NlistState& s, const std::vector<unsigned char>& wet, __m512 radius2,
                  bool sorted_now) {
  const Params& p = s.params;
  const int live = s.live, groups = (live + 7) / 8;
  const int listless = kind_has_lists(s, kWall) ? 0 : std::min(groups, s.walls() / 8);
  const int* key = s.sorted_key.data();
  s.ell_offset.resize(groups);
  s.ell_length.resize(groups);
  // room_before[g]: the rooms of the groups before g, and where each range starts.
  std::vector<std::size_t> room_before(groups + 1, 0), thread_room;
  // Each thread's candidates by key, for the keys its groups hold (its own slice).
  const std::size_t slice = (2 * static_cast<std::size_t>(p.buckets) + 32) / 16 * 16;
  if (sorted_now && s.candidates_scratch.size() < slice * omp_get_max_threads())
    s.candidates_scratch.resize(slice * omp_get_max_threads());
  const std::size_t ell_size = s.ell.size();
  prepare_claims(s, omp_get_max_threads());
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    thread_room.assign(threads + 1, 0);
#pragma omp for schedule(static) nowait
    for (int g = 0; g < listless; ++g) {
      s.ell_offset[g] = s.ell_length[g] = 0;
      unsigned char* const dry = s.dry.data() + 8 * g;  // a byte's store may alias anything
      if (wet.empty()) {
        std::fill(dry, dry + 8, 0);
        continue;
      }
      const double *x = s.x.data() + 8 * g, *y = s.y.data() + 8 * g, *z = s.z.data() + 8 * g;
      for (int l = 0; l < 8; ++l) dry[l] = dry_wall(p, wet, kWall, x[l], y[l], z[l]);
    }
    // Each thread's groups: their rooms, then (once every thread's total is known) their sums.
    const int g_lo =
        listless + static_cast<int>(static_cast<long>(groups - listless) * t / threads);
    const int g_hi =
        listless + static_cast<int>(static_cast<long>(groups - listless) * (t + 1) / threads);
    std::size_t total = 0;
    if (!sorted_now) {
      for (int g = g_lo; g < g_hi; ++g) total += room_before[g + 1] = group_room(s, g);
    } else if (g_lo < g_hi) {
      // Each particle still lies in the bucket it was sorted into: candidates counted once a
      // bucket, 16 buckets at a time, over the keys these groups hold (ascending).
      // The walls' keys, then the fluid's, each from its first to its last among these
      // particles: the buckets between two of a kind's are inside the grid (so are their
      // rows), those before the first may not be.
      const int k_first = 8 * g_lo, k_end = std::min(8 * g_hi, live);
      const int first_fluid =
          static_cast<int>(std::lower_bound(key + k_first, key + k_end, p.buckets) - key);
      int* const of_key = s.candidates_scratch.data() + slice * t;
      const int* const candidates_at = of_key - key[k_first];
      const auto count = [&](int c0, int c1, bool fluid) {  // keys [c0, c1] of one kind
        for (int c = c0; c <= c1; c += 16) {
          const __mmask16 lanes = static_cast<__mmask16>((1u << std::min(c1 + 1 - c, 16)) - 1);
          // 0 for the walls where walls have no lists.
          const __m512i n = fluid || kind_has_lists(s, kWall)
                                ? bucket_candidates_lanes(s, c % p.buckets, lanes, fluid)
                                : _mm512_setzero_si512();
          _mm512_storeu_si512(of_key + (c - key[k_first]), n);
        }
      };
      if (first_fluid > k_first) count(key[k_first], key[first_fluid - 1], false);
      if (first_fluid < k_end) count(key[first_fluid], key[k_end - 1], true);
      for (int g = g_lo; g < g_hi; ++g) {
        int most = 0;
        for (int k = 8 * g; k < std::min(8 * g + 8, live); ++k)
          most = std::max(most, candidates_at[key[k]]);
        total += room_before[g + 1] = static_cast<std::size_t>(most) + kOverrun;
      }
    }
    thread_room[t + 1] = total;
#pragma omp barrier
    std::size_t sum = 0;
    for (int q = 0; q <= t; ++q) sum += thread_room[q];
    for (int g = g_lo; g < g_hi; ++g) room_before[g + 1] = sum += room_before[g + 1];
#pragma omp barrier
    // Every thread cuts the same ranges; the padded lists grow (rarely) before any is written.
    const std::size_t rooms = room_before[groups];
    if (ell_size < 8 * rooms) {
#pragma omp single
      s.ell.resize(10 * rooms);
    }
    // The first group whose rooms before it reach `room`: where a cut by work falls.
    const auto group_at = [&](std::size_t room) {
      return static_cast<int>(
          std::lower_bound(room_before.begin() + listless, room_before.end() - 1, room) -
          room_before.begin());
    };
    RangeScratch scratch;
    if (s.affinity) {
      // The affinity schedule: this build's shares (equal rooms), for every kernel until the
      // next; each built in chunks of 32 groups, the last ones stolen.
#pragma omp single
      {
        s.share.assign(threads + 1, groups);
        for (int q = 0; q < threads; ++q) s.share[q] = group_at(rooms * q / threads);
      }
      claim_chunks(s, listless, groups, 32, [&](int g0, int g1) {
        build_range(s, wet, radius2, sorted_now, room_before, g0, g1, scratch);
      });
    } else {
      // The ranges shrink with the work left (each half a thread's share of it, down to a
      // 64th of a thread's share of the whole), so the threads end close together without
      // paying for many small ranges throughout (about 20 ranges at 2 threads). Every thread
      // cuts the same ones.
      std::vector<int> cut{listless};
      if (threads == 1) {
        cut.push_back(groups);
      } else {
        const std::size_t smallest = std::max<std::size_t>(rooms / (64 * threads), 1);
        for (std::size_t done = 0; done < rooms;) {
          done = std::min(rooms, done + std::max((rooms - done) / (2 * threads), smallest));
          const int end = done == rooms ? groups : group_at(done);
          if (end > cut.back()) cut.push_back(end);
        }
        if (cut.back() < groups) cut.push_back(groups);
      }
#pragma omp for schedule(dynamic, 1)
      for (int q = 0; q < static_cast<int>(cut.size()) - 1; ++q)
        build_range(s, wet, radius2, sorted_now, room_before, cut[q], cut[q + 1], scratch);
    }
  }
  s.ell_used = 8 * room_before[groups];
}

}  // namespace

// sorted_now: positions are those of the last sort (every particle in the bucket it was
// sorted into), so the lanes of a bucket are built together.
void build_list(NlistState& s, bool sorted_now) {
  const Phase phase(Kernel::list_build);
  const Params& p = s.params;
  const int n = static_cast<int>(s.size()), live = s.live;
  s.dry.resize(n);
  for (int k = live; k < n; ++k) s.dry[k] = 0;
  // Walls with no fluid in their 27 buckets need no list when the scene skips them.
  const auto wet =
      wet_buckets_if_skipping(p, live, s.type.data(), s.x.data(), s.y.data(), s.z.data(), 1);
  // Once the walls have their places (before the first sort there is nothing to prepare).
  const bool prepare_walls = s.phase.walls_sorted() && !s.phase.walls_prepared();
  if (prepare_walls) sum_wall_density(s);
  if (!s.phase.coordinates_fresh()) refresh_float_coordinates(s, true);
  if (prepare_walls) s.phase.walls_prepared_now();
  build_groups(s, wet, float_list_radius2(s), sorted_now);
  s.phase.lists_built();
  ++s.list_builds;
}

void build_lists(NlistState& s) {
  build_list(s, true);
}

}  // namespace mps::nlist_avx512
