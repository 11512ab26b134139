// The scalar parts of the list variants' per-thread wall sums (nlist_avx512/wall_sums.hpp,
// nlist_hwy/wall_sums-inl.h): their units, a thread's sums and buffer, their room, and the span
// of walls the threads touched. Plain C++ with internal linkage, so each translation unit,
// whatever its instruction set, has its own copy.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_wall_sums {
namespace {

// A weight is added to a wall's sum as an integer in units of 2^-48.
constexpr double kWallSumScale = 0x1p48;

// A thread's sums (one per wall) and the buffer its walk appends (wall, scaled weight) to, with
// room past kCapacity for one append of up to kWallRoom entries. Round: a functor from a
// scaled weight's address to the nearest integer (the variant's own instruction).
template <int kWallRoom, class Round>
struct WallSums {
  static constexpr int kCapacity = 512;
  long long* sum;
  int walls;  // NlistState::walls(), kept here: the walk's stores may alias the state
  int first = std::numeric_limits<int>::max(), last = -1;  // the walls touched
  int count = 0;
  alignas(64) int wall[kCapacity + kWallRoom];
  alignas(64) double scaled[kCapacity + 8];

  void flush() {
    for (int i = 0; i < count; ++i) {
      const int k = wall[i];
      sum[k] += Round{}(scaled + i);
      first = std::min(first, k), last = std::max(last, k);
    }
    count = 0;
  }
};

// A Round in plain C++: to nearest, as the default rounding mode.
struct RoundScaledByLlrint {
  long long operator()(const double* scaled) const { return std::llrint(*scaled); }
};

// Room for `threads` threads' arrays (before the parallel region; new room is zero).
inline void size_wall_sums(NlistState& s, int threads) {
  const std::size_t need = static_cast<std::size_t>(threads) * s.walls();
  if (s.wall_sum.size() < need) s.wall_sum.resize(need, 0);
  s.wall_sum_span.resize(2 * threads);
}

// Points a thread's WallSums at its array (inside the parallel region).
template <class Sums>
inline void attach_wall_sums(NlistState& s, int thread, Sums& mine) {
  mine.sum = s.wall_sum.data() + thread * static_cast<std::size_t>(s.walls());
  mine.walls = s.walls();
}

// Inside the parallel region after the walk, on every thread: adds what is left in this thread's
// buffer (a WallSums of nlist_avx512 or nlist_hwy) to its sums, publishes the span of walls they
// touched and, once every thread has, returns the span [first, last] of all.
template <class Sums>
inline std::pair<int, int> flush_wall_sums(NlistState& s, Sums& mine, int thread, int threads) {
  mine.flush();
  s.wall_sum_span[2 * thread] = mine.first, s.wall_sum_span[2 * thread + 1] = mine.last;
#pragma omp barrier
  int all_first = std::numeric_limits<int>::max(), all_last = -1;
  for (int t = 0; t < threads; ++t)
    all_first = std::min(all_first, s.wall_sum_span[2 * t]),
    all_last = std::max(all_last, s.wall_sum_span[2 * t + 1]);
  return {all_first, all_last};
}

}  // namespace
}  // namespace mps::nlist_wall_sums
