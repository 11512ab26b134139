// The scalar parts of the list variants' counting sort by (kind, bucket) (nlist_avx512/bucket.cpp,
// nlist_hwy/bucket.cpp): the range and keys sorted, the scratch, a key's offsets, the permutation
// and the copy back with the list build's coordinates (written alike for a build without a
// sort); and the kernels that run the sort (bucket, update1). Plain C++ with internal
// linkage, so each translation unit, whatever its instruction set, has its own copy.
#pragma once

#include <algorithm>
#include <cstddef>
#include <initializer_list>
#include <vector>

#include "kernels/parallel_region.hpp"
#include "variants/common/aligned.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_sort {
namespace {

// What a sort covers: the particles [first, n) (all before the walls' first sort, then the
// fluid and the ghosts after the walls: walls never move) and their keys [key0, 2B] (a wall's
// bucket, the fluid's after the walls', the ghosts' last), counted from key0: `keys` of them.
struct SortRange {
  int first, key0, keys;
};

inline SortRange sort_range(const NlistState& s) {
  const bool walls_sorted = s.phase.walls_sorted();
  const int key0 = walls_sorted ? s.params.buckets : 0;
  return {walls_sorted ? s.walls() : 0, key0, 2 * s.params.buckets + 1 - key0};
}

// The arrays a sort permutes in double, in the order of their scratch copies (sort_doubles):
// the coordinates first, the accelerations 6 to 8.
constexpr int kSortedDoubles = 10;
inline bool is_acceleration(int a) {
  return a >= 6 && a <= 8;
}

// The scratch of a sort of n particles: keys and order, a copy of each permuted array, and the
// list build's float and reference coordinates that the copy back writes.
inline void size_scratch(NlistState& s, int n) {
  s.key.resize(n), s.order.resize(n), s.sorted_key.resize(n);
  s.sort_doubles.resize(kSortedDoubles);
  for (int a = 0; a < kSortedDoubles; ++a) s.sort_doubles[a].resize(n);
  s.sort_type.resize(n), s.sort_id.resize(n);
  for (AlignedVector<float>* a : {&s.xf, &s.yf, &s.zf}) a->resize(n);
  for (AlignedVector<double>* a : {&s.x0, &s.y0, &s.z0}) a->resize(n);
}

// Key-major offsets over (key, thread) for key b, from `offset`: start[b] = offset, and each
// thread's count of b (count[q * keys + b]) becomes its first destination, the threads in
// order; returns the offset after the key.
inline int place_key(std::vector<int>& count, std::vector<int>& start, int keys, int threads, int b,
                     int offset) {
  start[b] = offset;
  for (int q = 0; q < threads; ++q) {
    int& c = count[static_cast<std::size_t>(q) * keys + b];
    const int here = c;
    c = offset;
    offset += here;
  }
  return offset;
}

template <class Array>
inline void permute_into(const Array& from, Array& to, const std::vector<int>& order, int lo,
                         int hi) {
  for (int j = lo; j < hi; ++j) to[j] = from[order[j]];
}

template <class Array>
inline void copy_back(const Array& from, Array& to, int lo, int hi) {
  std::copy(from.begin() + lo, from.begin() + hi, to.begin() + lo);
}

// A coordinate copied back, and with it the list build's: relative to the domain's corner in
// float (ghosts at +inf), and the position the lists will date from.
inline void copy_back_coordinate(const AlignedVector<double>& from, AlignedVector<double>& to,
                                 AlignedVector<float>& as_float, AlignedVector<double>& at_build,
                                 double corner, int lo, int hi) {
  for (int j = lo; j < hi; ++j) {
    to[j] = at_build[j] = from[j];
    as_float[j] = static_cast<float>(from[j] - corner);
  }
}

// The list build's coordinates of the particles [first, n) from their positions: relative to
// the domain's corner in float (ghosts at +inf) and, with `reference`, the positions the lists
// will date from (for a build that follows no sort, which writes both).
inline void write_list_coordinates(NlistState& s, int first, bool reference) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  s.xf.resize(n), s.yf.resize(n), s.zf.resize(n);
  if (reference) s.x0.resize(n), s.y0.resize(n), s.z0.resize(n);
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel for schedule(static)
    for (int k = first; k < n; ++k) {
      s.xf[k] = static_cast<float>(s.x[k] - p.domain_min[0]);
      s.yf[k] = static_cast<float>(s.y[k] - p.domain_min[1]);
      s.zf[k] = static_cast<float>(s.z[k] - p.domain_min[2]);
      if (reference) s.x0[k] = s.x[k], s.y0[k] = s.y[k], s.z0[k] = s.z[k];
    }
  }
}

// A thread's part of the permutation, the destinations [lo, hi) (after the scatter wrote
// order): each permuted array into its scratch copy (the accelerations only with
// move_accelerations), and each particle's new index (where) and key (sorted_key).
inline void permute_to_scratch(NlistState& s, bool move_accelerations, int key0, int lo, int hi) {
  AlignedVector<double>* const doubles[kSortedDoubles] = {&s.x, &s.y,  &s.z,  &s.u,  &s.v,
                                                          &s.w, &s.ax, &s.ay, &s.az, &s.p};
  for (int a = 0; a < kSortedDoubles; ++a)
    if (move_accelerations || !is_acceleration(a))
      permute_into(*doubles[a], s.sort_doubles[a], s.order, lo, hi);
  permute_into(s.type, s.sort_type, s.order, lo, hi);
  for (int j = lo; j < hi; ++j) {
    const int i = s.id[s.order[j]];
    s.sort_id[j] = i;
    s.where[i] = j;
    s.sorted_key[j] = s.key[s.order[j]] + key0;
  }
}

// A thread's part of the copy back, [lo, hi) (once every thread has permuted: the scratch is
// read whole), the list build's coordinates alongside.
inline void copy_back_from_scratch(NlistState& s, bool move_accelerations, int lo, int hi) {
  AlignedVector<double>* const doubles[kSortedDoubles] = {&s.x, &s.y,  &s.z,  &s.u,  &s.v,
                                                          &s.w, &s.ax, &s.ay, &s.az, &s.p};
  AlignedVector<float>* const as_float[] = {&s.xf, &s.yf, &s.zf};
  AlignedVector<double>* const at_build[] = {&s.x0, &s.y0, &s.z0};
  for (int a = 0; a < 3; ++a)
    copy_back_coordinate(s.sort_doubles[a], *doubles[a], *as_float[a], *at_build[a],
                         s.params.domain_min[a], lo, hi);
  for (int a = 3; a < kSortedDoubles; ++a)
    if (move_accelerations || !is_acceleration(a))
      copy_back(s.sort_doubles[a], *doubles[a], lo, hi);
  copy_back(s.sort_type, s.type, lo, hi);
  copy_back(s.sort_id, s.id, lo, hi);
}

// After the sort: the buckets' starts (start[b] that of key b from key0), the live particles'
// end, and every particle's list coordinates marked current (the walls' were written by the
// first sort, which covered them, and walls never move).
inline void finish_sort(NlistState& s, const std::vector<int>& start, int key0, int keys) {
  std::copy(start.begin(), start.end() - 1, s.bucket_start.begin() + key0);
  s.live = start[keys - 1];
  s.phase.sorted();
}

// The bucket kernel: sort() unless update1 sorted the particles where they are (only update2's
// a dt^2 has moved them since).
template <class Sort>
inline void sort_unless_set_up(NlistState& s, Sort&& sort) {
  s.fluid_density_ready = false;
  if (!s.phase.set_up_by_update1()) sort();
}

// update1 (UpPcl1): sort_moving(), a sort whose first pass makes the move (over every particle
// before the walls' first sort, then over the fluid and the ghosts after it: walls never move),
// then build() the lists where the fluid now is. Collision, pressure and the gradient see these
// positions, so their walks need no skin; the next step's viscosity sees them moved by update2's
// a dt^2 only.
template <class SortMoving, class Build>
inline void move_sort_and_list(NlistState& s, SortMoving&& sort_moving, Build&& build) {
  s.phase.moved_by_update1();
  s.fluid_density_ready = false;
  sort_moving();
  build();
  s.phase.listed_by_update1();
}

}  // namespace
}  // namespace mps::nlist_sort
