// nlist_avx512's list candidates: the float coordinates the list build tests, the candidates
// of a bucket's 27 neighbours (9 contiguous rows of the sorted state) copied into one run, and
// the distance test that writes a particle's list from a run on 16 float lanes (coordinates
// relative to the domain's corner, the radius widened by the rounding bound, so a list holds
// every pair the fp64 test would keep). AVX-512 translation units only.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "variants/common/avx512.hpp"
#include "variants/common/nlist_sort.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {
namespace {

constexpr std::size_t kOverrun = 16;  // each compress stores a whole register

// Float coordinates relative to the domain's corner (ghosts at +inf); for a full build also
// the positions the lists date from. The walls' once their places are fixed (they never move).
inline void refresh_float_coordinates(NlistState& s, bool full_build) {
  nlist_sort::write_list_coordinates(s, s.phase.walls_prepared() ? s.walls() : 0, full_build);
}

// The list radius in float (NlistState::float_list_radius2), in every lane.
inline __m512 float_list_radius2(const NlistState& s) {
  return _mm512_set1_ps(s.float_list_radius2());
}

// Where the sort's keys of a kind start: kind 0 the fluid, 1 the walls (sorted first).
inline int kind_base(const Params& p, int kind) {
  return kind == 0 ? p.buckets : 0;
}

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
          const __mmask16 tail = left >= 16 ? static_cast<__mmask16>(0xFFFF)
                                            : static_cast<__mmask16>((1u << left) - 1);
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
inline void write_bucket_lists_from_run(const NlistState& s, __m512 radius2,
                                        const CandidateRun& run, const int* members, int m,
                                        int** outs) {
  // The members' coordinates in local arrays: the whole-register stores below may alias any
  // memory, so values read through the state would be reloaded every time.
  constexpr int kMost = 512;
  alignas(64) float mx[kMost], my[kMost], mz[kMost];
  for (int q = 0; q < m; ++q)
    mx[q] = s.xf[members[q]], my[q] = s.yf[members[q]], mz[q] = s.zf[members[q]];
  for (int j = 0; j < run.count; j += 16) {
    const int left = run.count - j;
    const __mmask16 tail =
        left >= 16 ? static_cast<__mmask16>(0xFFFF) : static_cast<__mmask16>((1u << left) - 1);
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
          may_meet_itself ? _mm512_mask_cmpneq_epi32_mask(near, idx, _mm512_set1_epi32(members[q]))
                          : near;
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

}  // namespace
}  // namespace mps::nlist_avx512
