// nlist_avx512 neighbour list (in the table's relocate slot: the layout's per-step set-up):
// for every fluid particle (and wall, in nlist_avx512_mixed) the sorted indices within re +
// skin, from the 9 contiguous rows of its 27 buckets (each bucket's rows copied into one run).
// The distance test runs on 16 float lanes, on coordinates taken relative to the domain's
// corner in double before rounding, against a radius widened by the rounding bound, so the
// list holds every pair the fp64 test would keep (and a few more, which the kernels' fp64
// cutoffs drop); kept with compress stores. Built bucket by bucket into a scratch that stays
// in cache, then transposed group by group (8 consecutive particles, the padded layout's unit)
// straight into the padded (ELLPACK) lists the kernels read; contiguous ranges of groups, each
// in a region sized by their candidates, taken dynamically by the threads (under the affinity
// schedule: each thread its share's chunks, the others' last ones stolen). In a run update1
// builds it (build_lists) where the fluid has moved to, and relocate only checks update2's
// moves (update2 measured them); then, as after any move, only the groups holding a list that
// can have missed a pair are rebuilt (ensure_list).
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
// the positions the lists date from. The walls' once their places are fixed (they never move).
void refresh_float_coordinates(NlistState& s, bool full_build) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  s.xf.resize(n), s.yf.resize(n), s.zf.resize(n);
  if (full_build) s.x0.resize(n), s.y0.resize(n), s.z0.resize(n);
  const int first = s.walls_prepared ? s.walls() : 0;
#pragma omp parallel for schedule(static)
  for (int k = first; k < n; ++k) {
    s.xf[k] = static_cast<float>(s.x[k] - p.domain_min[0]);
    s.yf[k] = static_cast<float>(s.y[k] - p.domain_min[1]);
    s.zf[k] = static_cast<float>(s.z[k] - p.domain_min[2]);
    if (full_build) s.x0[k] = s.x[k], s.y0[k] = s.y[k], s.z0[k] = s.z[k];
  }
}

// The list radius in float (NlistState::float_list_radius2), in every lane.
__m512 float_list_radius2(const NlistState& s) { return _mm512_set1_ps(s.float_list_radius2()); }

// Where the sort's keys of a kind start: kind 0 the fluid, 1 the walls (sorted first).
inline int kind_base(const Params& p, int kind) { return kind == 0 ? p.buckets : 0; }

// Candidates of the 9 rows around bucket b: the fluid's, and for a fluid particle the walls'
// too (a wall's list, where walls have lists, holds only fluid).
inline std::size_t bucket_candidates(const NlistState& s, int b, bool fluid) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  std::size_t total = 0;
  for (int kind = 0; kind <= static_cast<int>(fluid); ++kind)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int row = kind_base(p, kind) + b + dz * p.nbxy + dy * p.nbx - 1;
        total += start[row + 3] - start[row];
      }
  return total;
}

// bucket_candidates of buckets b0, b0 + 1, ... (the lanes of `lanes`), 16 at a time.
inline __m512i bucket_candidates_lanes(const NlistState& s, int b0, __mmask16 lanes, bool fluid) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  __m512i total = _mm512_setzero_si512();
  for (int kind = 0; kind <= static_cast<int>(fluid); ++kind)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int* row = start + kind_base(p, kind) + b0 + dz * p.nbxy + dy * p.nbx - 1;
        total = _mm512_add_epi32(total, _mm512_sub_epi32(_mm512_maskz_loadu_epi32(lanes, row + 3),
                                                         _mm512_maskz_loadu_epi32(lanes, row)));
      }
  return total;
}

// How long k's list can be: the candidates around where it is now.
inline std::size_t candidates(const NlistState& s, int k) {
  return bucket_candidates(s, bucket_of(s.params, s.x[k], s.y[k], s.z[k]), s.type[k] == kFluid);
}

// The candidates of the rows around a bucket copied into one run (coordinates and sorted
// indices), so a bucket's members test them 16 at a time with one partial chunk at the end,
// not one per row: 18 rows of about 35 fill 16-lane chunks only about 70 %. The order is the
// rows' (the lists come out exactly as write_bucket_lists writes them).
struct CandidateRun {
  AlignedVector<float> x, y, z;
  AlignedVector<int> idx;
  int count = 0;
  int self_lo = 0, self_hi = 0;  // where a member can meet itself (right after the sort)
  void reserve(std::size_t n) {
    if (x.size() < n + 16) x.resize(n + 16), y.resize(n + 16), z.resize(n + 16), idx.resize(n + 16);
  }
};

// Fills run with the candidates of bucket b's rows (room for bucket_candidates + 16).
inline void collect_candidates(const NlistState& s, int b, bool fluid, CandidateRun& run) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  const __m512i lanes = _mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0);
  // Pointers held locally: the whole-register stores may alias the state's.
  const float *xf = s.xf.data(), *yf = s.yf.data(), *zf = s.zf.data();
  float *rx = run.x.data(), *ry = run.y.data(), *rz = run.z.data();
  int* ridx = run.idx.data();
  const int nbx = p.nbx, nbxy = p.nbxy;
  int at = 0;
  for (int kind = 0; kind <= static_cast<int>(fluid); ++kind)
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int row = kind_base(p, kind) + b + dz * nbxy + dy * nbx - 1;
        const int first = start[row], end = start[row + 3];
        if (kind == 0 && dz == 0 && dy == 0) run.self_lo = at, run.self_hi = at + end - first;
        for (int j = first; j < end; j += 16) {
          // Whole registers stored: the next row's copy overwrites what lies past this one's end.
          const int left = end - j;
          const __mmask16 tail =
              left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1);
          _mm512_storeu_ps(rx + at, _mm512_maskz_loadu_ps(tail, xf + j));
          _mm512_storeu_ps(ry + at, _mm512_maskz_loadu_ps(tail, yf + j));
          _mm512_storeu_ps(rz + at, _mm512_maskz_loadu_ps(tail, zf + j));
          _mm512_storeu_si512(ridx + at, _mm512_add_epi32(_mm512_set1_epi32(j), lanes));
          at += std::min(left, 16);
        }
      }
  run.count = at;
  if (!fluid) run.self_lo = run.self_hi = 0;
}

// The lists of m particles of one kind (fluid or wall) around one bucket, at once, from its
// collected run: one load of 16 candidates serves all of them, and the loop exits that
// mispredict are paid once per bucket, not once per particle. members[q]'s list goes to outs[q]
// (room for its candidates + kOverrun), advanced past its end.
inline void write_bucket_lists_from_run(const NlistState& s, __m512 radius2, const CandidateRun& run,
                                        const int* members, int m, int** outs) {
  // The members' coordinates in local arrays: the whole-register stores below may alias any
  // memory, so values read through the state would be reloaded every time.
  constexpr int kMost = 512;
  alignas(64) float mx[kMost], my[kMost], mz[kMost];
  for (int q = 0; q < m; ++q) mx[q] = s.xf[members[q]], my[q] = s.yf[members[q]], mz[q] = s.zf[members[q]];
  for (int j = 0; j < run.count; j += 16) {
    const int left = run.count - j;
    const __mmask16 tail = left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1);
    const __m512 xj = _mm512_load_ps(run.x.data() + j);
    const __m512 yj = _mm512_load_ps(run.y.data() + j);
    const __m512 zj = _mm512_load_ps(run.z.data() + j);
    const __m512i idx = _mm512_load_si512(run.idx.data() + j);
    const bool may_meet_itself = j < run.self_hi && j + 16 > run.self_lo;
    for (int q = 0; q < m; ++q) {
      const __m512 dx = _mm512_sub_ps(xj, _mm512_set1_ps(mx[q]));
      const __m512 dy = _mm512_sub_ps(yj, _mm512_set1_ps(my[q]));
      const __m512 dz = _mm512_sub_ps(zj, _mm512_set1_ps(mz[q]));
      // Fused multiply-adds: this test only has to keep a superset (the radius is widened).
      const __m512 d2 = _mm512_fmadd_ps(dz, dz, _mm512_fmadd_ps(dy, dy, _mm512_mul_ps(dx, dx)));
      const __mmask16 near = _mm512_mask_cmp_ps_mask(tail, d2, radius2, _CMP_LT_OQ);
      const __mmask16 keep =
          may_meet_itself ? _mm512_mask_cmpneq_epi32_mask(near, idx, _mm512_set1_epi32(members[q])) : near;
      // Compress in a register and store all 16 lanes (the room allows it): a compress straight
      // to memory is several times slower.
      _mm512_storeu_si512(outs[q], _mm512_maskz_compress_epi32(keep, idx));
      outs[q] += __builtin_popcount(keep);
    }
  }
}

// Writes k's list, from the buckets around where it is now, at out (room for candidates(k) +
// kOverrun) and returns its end. It has moved since the sort: it may meet itself anywhere.
inline int* write_list(const NlistState& s, __m512 radius2, int k, int* out, CandidateRun& run) {
  const bool fluid = s.type[k] == kFluid;
  run.reserve(candidates(s, k));
  collect_candidates(s, bucket_of(s.params, s.x[k], s.y[k], s.z[k]), fluid, run);
  run.self_lo = 0, run.self_hi = run.count;
  int* outs[1] = {out};
  write_bucket_lists_from_run(s, radius2, run, &k, 1, outs);
  return outs[0];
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

// Transposes 8 lane lists (lane l: len[l] entries at from[l]) into `slots` padded slots at
// out, each lane padded with its own index: 8 slots at a time, in registers, all 8 stored (up
// to 7 slots past the end, inside the room of kOverrun: a store loop of variable length
// compiles to a slow rep movs).
inline void transpose_into(int g, const int* const (&from)[8], const int (&len)[8], int slots, int* out) {
  for (int t0 = 0; t0 < slots; t0 += 8) {
    __m256i r[8];
    for (int lane = 0; lane < 8; ++lane) {
      const int have = std::clamp(len[lane] - t0, 0, 8);
      r[lane] = _mm512_castsi512_si256(_mm512_mask_loadu_epi32(
          _mm512_set1_epi32(8 * g + lane), static_cast<__mmask16>((1u << have) - 1), from[lane] + t0));
    }
    transpose8x8(r);
    for (int t = 0; t < 8; ++t) _mm256_store_si256(reinterpret_cast<__m256i*>(out + 8 * (t0 + t)), r[t]);
  }
}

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
inline void build_group(NlistState& s, const std::vector<unsigned char>& wet, __m512 radius2, int g, int* scratch,
                        std::size_t room, CandidateRun& run, int (&len)[8]) {
  for (int lane = 0; lane < 8; ++lane) {
    const int k = 8 * g + lane;
    int* mine = scratch + lane * room;
    len[lane] = needs_list(s, wet, k) ? static_cast<int>(write_list(s, radius2, k, mine, run) - mine) : 0;
  }
}

// Transposes group g's lanes from their scratch rows (lane l at row(8g + l)) into the padded
// layout at base + at; returns the slots used.
template <class Row>
inline int pad_group(NlistState& s, int g, const int (&len)[8], Row row, int* out) {
  const int* from[8];
  for (int lane = 0; lane < 8; ++lane) from[lane] = row(8 * g + lane);
  const int slots = *std::max_element(len, len + 8);
  transpose_into(g, from, len, slots, out);
  s.ell_length[g] = slots;
  return slots;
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
void build_range(NlistState& s, const std::vector<unsigned char>& wet, __m512 radius2, bool sorted_now,
                 const std::vector<std::size_t>& room_before,
                 int lo, int hi, RangeScratch& scratch) {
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
      at += 8 * static_cast<std::size_t>(pad_group(s, g, len, [&](int k) { return rows + (k - 8 * g) * widest; }, base + at));
    }
    return;
  }
  int biggest = 0;
  for (int c = key_first; c <= key_last; ++c) biggest = std::max(biggest, start[c + 1] - start[c]);
  // A power of two (k % rows as a mask), at least a bucket and two groups.
  int rows = 16;
  while (rows < biggest + 16) rows *= 2;
  const int wrap = rows - 1;
  if (scratch.rows.size() < static_cast<std::size_t>(rows) * widest) scratch.rows.resize(static_cast<std::size_t>(rows) * widest);
  if (scratch.lengths.size() < static_cast<std::size_t>(rows)) scratch.lengths.resize(rows);
  int* const ring = scratch.rows.data();
  int* const lengths = scratch.lengths.data();  // every particle's is set before its group is padded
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
      if (!collected) collect_candidates(s, fluid ? c - p.buckets : c, fluid, run), collected = true;
      write_bucket_lists_from_run(s, radius2, run, members, m, outs);
      for (int q = 0; q < m; ++q) lengths[members[q] & wrap] = static_cast<int>(outs[q] - row(members[q]));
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
// every kernel keeps until the next build, and each thread builds its own share in chunks. Each range writes its own part of the padded lists, so
// ranges are independent. Where walls have no lists, the groups of walls only are skipped
// (their dry flags still set). The rooms are summed by a two-level scan, each thread over its
// own groups, in the same parallel region as the build.
void build_groups(NlistState& s, const std::vector<unsigned char>& wet, __m512 radius2, bool sorted_now) {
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
    const int g_lo = listless + static_cast<int>(static_cast<long>(groups - listless) * t / threads);
    const int g_hi = listless + static_cast<int>(static_cast<long>(groups - listless) * (t + 1) / threads);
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
      const int first_fluid = static_cast<int>(std::lower_bound(key + k_first, key + k_end, p.buckets) - key);
      int* const of_key = s.candidates_scratch.data() + slice * t;
      const int* const candidates_at = of_key - key[k_first];
      const auto count = [&](int c0, int c1, bool fluid) {  // keys [c0, c1] of one kind
        for (int c = c0; c <= c1; c += 16) {
          const __mmask16 lanes = static_cast<__mmask16>((1u << std::min(c1 + 1 - c, 16)) - 1);
          // 0 for the walls where walls have no lists.
          const __m512i n = fluid || kind_has_lists(s, kWall) ? bucket_candidates_lanes(s, c % p.buckets, lanes, fluid)
                                                              : _mm512_setzero_si512();
          _mm512_storeu_si512(of_key + (c - key[k_first]), n);
        }
      };
      if (first_fluid > k_first) count(key[k_first], key[first_fluid - 1], false);
      if (first_fluid < k_end) count(key[first_fluid], key[k_end - 1], true);
      for (int g = g_lo; g < g_hi; ++g) {
        int most = 0;
        for (int k = 8 * g; k < std::min(8 * g + 8, live); ++k) most = std::max(most, candidates_at[key[k]]);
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
      return static_cast<int>(std::lower_bound(room_before.begin() + listless, room_before.end() - 1, room) -
                              room_before.begin());
    };
    RangeScratch scratch;
    if (s.affinity) {
      // The affinity schedule: this build's shares (equal rooms), for every kernel until the
      // next; each built in chunks of 32 groups, the last ones stolen.
#pragma omp single
      {
        s.share.assign(threads + 1, groups);
        for (int q = 0; q < threads; ++q)
          s.share[q] = group_at(rooms * q / threads);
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

// The wall-wall part of every wall's number density, in fp64 as the pressure kernel sums it
// (from the refined 1/r), from the walls' buckets as sorted: once, since walls never move.
void sum_wall_density(NlistState& s) {
  const Params& p = s.params;
  const int* start = s.bucket_start.data();
  const __m512i lanes = _mm512_set_epi64(7, 6, 5, 4, 3, 2, 1, 0);
  long pairs = 0;
  s.wall_density_sorted.resize(s.walls());
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : pairs)
  for (int k = 0; k < s.walls(); ++k) {
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2), floor2 = _mm512_set1_pd(p.min_dist2);
    const __m512d xi = _mm512_set1_pd(s.x[k]), yi = _mm512_set1_pd(s.y[k]), zi = _mm512_set1_pd(s.z[k]);
    const int b = bucket_of(p, s.x[k], s.y[k], s.z[k]);
    __m512d n = _mm512_setzero_pd();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int row = b + dz * p.nbxy + dy * p.nbx - 1;
        for (int j = start[row], end = start[row + 3]; j < end; j += 8) {
          const __mmask8 tail = simd::tail_mask(end - j);
          const __mmask8 other = _mm512_mask_cmpneq_epi64_mask(
              tail, _mm512_add_epi64(_mm512_set1_epi64(j), lanes), _mm512_set1_epi64(k));
          const __m512d dx = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.x.data() + j), xi);
          const __m512d dy2 = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.y.data() + j), yi);
          const __m512d dz2 = _mm512_sub_pd(_mm512_maskz_loadu_pd(tail, s.z.data() + j), zi);
          const __m512d dist2 = simd::separation2(dx, dy2, dz2, floor2);
          const __mmask8 m = simd::below(other, dist2, re2);
          n = _mm512_mask_add_pd(n, m, n, simd::weight_from_inverse(m, simd::inverse_distance(dist2), re));
          pairs += __builtin_popcount(m);
        }
      }
    s.wall_density[s.id[k]] = s.wall_density_sorted[k] = _mm512_reduce_add_pd(n);
  }
  s.static_wall_pairs = pairs;
}

// sorted_now: positions are those of the last sort (every particle in the bucket it was
// sorted into), so the lanes of a bucket are built together.
void build_list(NlistState& s, bool sorted_now) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size()), live = s.live;
  s.dry.resize(n);
  for (int k = live; k < n; ++k) s.dry[k] = 0;
  // Walls with no fluid in their 27 buckets need no list when the scene skips them.
  const auto wet = wet_buckets_if_skipping(p, live, s.type.data(), s.x.data(), s.y.data(), s.z.data(), 1);
  // Once the walls have their places (before the first sort there is nothing to prepare).
  const bool prepare_walls = s.walls_sorted && !s.walls_prepared;
  if (prepare_walls) sum_wall_density(s);
  if (!s.list_coordinates_fresh) refresh_float_coordinates(s, true);
  s.list_coordinates_fresh = s.moves_measured = false;
  s.walls_prepared = s.walls_prepared || prepare_walls;
  build_groups(s, wet, float_list_radius2(s), sorted_now);
  s.moved = false;
  s.relisted_since_build = false;
  ++s.list_builds;
}

// New lists for the particles in `which` (ascending): their groups rebuilt after ell_used, the
// other lanes' lists copied from the old padded slots (each ends where its own index starts
// the padding: no list holds its own particle).
void relist(NlistState& s, const std::vector<int>& which) {
  refresh_float_coordinates(s, false);
  const __m512 radius2 = float_list_radius2(s);
  std::vector<int> groups;
  for (int k : which)
    if (groups.empty() || groups.back() != k / 8) groups.push_back(k / 8);
  const int m = static_cast<int>(groups.size());
  std::vector<unsigned char> relisted(8 * static_cast<std::size_t>(m), 0);
  for (std::size_t q = 0, i = 0; i < which.size(); ++i) {
    while (groups[q] != which[i] / 8) ++q;
    relisted[8 * q + which[i] % 8] = 1;
  }
  std::vector<std::size_t> room(m), at(m + 1, s.ell_used);
  for (int q = 0; q < m; ++q) {
    std::size_t most = static_cast<std::size_t>(s.ell_length[groups[q]]);
    for (int lane = 0; lane < 8; ++lane)
      if (relisted[8 * q + lane]) most = std::max(most, candidates(s, 8 * groups[q] + lane));
    room[q] = most + kOverrun;
    at[q + 1] = at[q] + 8 * room[q];
  }
  if (s.ell.size() < at[m]) s.ell.resize(at[m] + at[m] / 4);
#pragma omp parallel
  {
    AlignedVector<int> scratch;
    CandidateRun run;
#pragma omp for schedule(dynamic, 4)
    for (int q = 0; q < m; ++q) {
      const int g = groups[q];
      scratch.resize(8 * room[q]);
      int len[8];
      const int* from[8];
      const int* old = s.ell.data() + s.ell_offset[g];
      for (int lane = 0; lane < 8; ++lane) {
        const int k = 8 * g + lane;
        int* mine = scratch.data() + lane * room[q];
        from[lane] = mine;
        if (relisted[8 * q + lane]) {
          len[lane] = static_cast<int>(write_list(s, radius2, k, mine, run) - mine);
          continue;
        }
        int t = 0;
        for (; t < s.ell_length[g] && old[8 * t + lane] != k; ++t) mine[t] = old[8 * t + lane];
        len[lane] = t;
      }
      const int slots = *std::max_element(len, len + 8);
      transpose_into(g, from, len, slots, s.ell.data() + at[q]);
      s.ell_offset[g] = static_cast<int>(at[q]);
      s.ell_length[g] = slots;
    }
  }
  s.ell_used = at[m];
}

}  // namespace

void build_lists(NlistState& s) { build_list(s, true); }

void relocate(NlistState& s) {
  if (!s.sorted_in_update1) return build_list(s, true);
  s.sorted_in_update1 = false;
  ensure_list(s);  // update2 moved the fluid by a dt^2 since
}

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
  double worst = 0.0;
  if (s.moves_measured) {
    worst = s.worst_move;  // update2 measured the fluid's moves as it made them
  } else {
    s.moved_by.resize(live);
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (int k = 0; k < live; ++k) {
      // Walls do not move; ghosts are far away on purpose and have no list.
      const double d = s.type[k] == kFluid ? moved_since_list(s, k) : 0.0;
      s.moved_by[k] = d;
      worst = std::max(worst, d);
    }
  }
  s.moves_measured = false;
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
  // The particles to relist, ascending: each thread marks its contiguous range, then the
  // ranges are joined in order.
  std::vector<int> which, count;
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    count.assign(threads + 1, 0);
    const int lo = static_cast<int>(static_cast<long>(live) * t / threads);
    const int hi = static_cast<int>(static_cast<long>(live) * (t + 1) / threads);
    const auto selected = [&](int k) { return s.type[k] == kFluid && s.moved_by[k] + worst >= s.skin; };
    int mine = 0;
    for (int k = lo; k < hi; ++k) mine += selected(k);
    count[t + 1] = mine;
#pragma omp barrier
#pragma omp single
    {
      for (int q = 0; q < threads; ++q) count[q + 1] += count[q];
      which.resize(count[threads]);
    }
    int at = count[t];
    for (int k = lo; k < hi; ++k)
      if (selected(k)) which[at++] = k;
  }
  relist(s, which);
  s.relisted_since_build = true;
  ++s.list_partial_rebuilds;
  s.particles_relisted += static_cast<long>(which.size());
}

}  // namespace mps::nlist_avx512
