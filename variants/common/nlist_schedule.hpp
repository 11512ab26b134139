// The list variants' groups of 8 particles: which lanes a kernel works for, and the loops over
// the groups by the tuning's OpenMP schedule, or by the affinity schedule (each thread the same
// share of the groups in every kernel of a step, taken in chunks, the others' last chunks
// stolen). Plain C++ with internal linkage, so each translation unit, whatever its instruction
// set, has its own copy.
#pragma once

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <utility>

#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_schedule {
namespace {

// The first group holding fluid: the walls are sorted first (none before the first sort).
inline int first_fluid_group(const NlistState& s) {
  return s.walls() / 8;
}

// The lanes of `bits` (lane l: particle 8g + l) whose pressure is computed: all but the dry
// walls (kernels/dry_walls.hpp).
inline unsigned without_dry_walls(const NlistState& s, int g, unsigned bits) {
  for (int l = 0; l < 8; ++l)
    if (((bits >> l) & 1) && s.dry[8 * g + l]) bits &= ~(1u << l);
  return bits;
}

// Whether the affinity schedule partitions this region's loops: the tuning asks for it and the
// last list build set shares for this many threads.
inline bool shares_apply(const NlistState& s, int threads) {
  return s.affinity && static_cast<int>(s.share.size()) == threads + 1;
}

// Thread t's part of [lo, hi): its share (in units of `unit` per group) where shares apply,
// else the t-th of equal parts; the first part starts at lo and the last ends at hi.
inline std::pair<int, int> my_part(const NlistState& s, int lo, int hi, int unit, int t,
                                   int threads) {
  if (!shares_apply(s, threads))
    return {lo + static_cast<int>(static_cast<long>(hi - lo) * t / threads),
            lo + static_cast<int>(static_cast<long>(hi - lo) * (t + 1) / threads)};
  const auto at = [&](int q) {
    return q == 0 ? lo
           : q == threads
               ? hi
               : std::clamp(static_cast<int>(static_cast<long>(unit) * s.share[q]), lo, hi);
  };
  return {at(t), std::max(at(t), at(t + 1))};
}

// The cursors for `threads` shares, before a region that claims chunks (serial code).
inline void prepare_claims(NlistState& s, int threads) {
  if (s.cursors.count < threads)
    s.cursors.at.reset(new NlistState::ShareCursors::Cursor[threads]), s.cursors.count = threads;
  if (++s.walk == 0) s.walk = 1;  // 0 marks a cursor no walk has used
}

// Inside a parallel region: range(g0, g1) over chunks of `chunk` groups covering [lo, hi)
// once. By the affinity schedule (prepare_claims first): each thread its share's chunks from
// the front, then the other shares' from their backs, one compare-and-swap on the share's
// cursor a chunk; each cursor is reset by the first thread to touch it in this walk.
template <class Range>
inline void claim_chunks(NlistState& s, int lo, int hi, int chunk, Range&& range) {
  const int threads = omp_get_num_threads(), t = omp_get_thread_num();
  const std::uint64_t walk = s.walk;
  // Chunks of a share stay below 2^16 (the cursor's fields).
  const auto chunk_of = [&](const std::pair<int, int>& part) {
    return std::max(chunk, (part.second - part.first + 65534) / 65535);
  };
  // Claims one chunk of share q (its part `part`) from the front or the back: its index, or -1.
  const auto claim = [&](int q, const std::pair<int, int>& part, bool front) {
    const int size = chunk_of(part);
    const std::uint64_t chunks =
        static_cast<std::uint64_t>((part.second - part.first + size - 1) / size);
    std::atomic<std::uint64_t>& cursor = s.cursors.at[q].left;
    std::uint64_t seen = cursor.load(std::memory_order_relaxed);
    for (;;) {
      const bool fresh = (seen >> 32) == walk;
      const std::uint64_t f = fresh ? (seen >> 16) & 0xFFFF : 0, b = fresh ? seen & 0xFFFF : chunks;
      if (f >= b) return -1;
      const std::uint64_t next = walk << 32 | (front ? (f + 1) << 16 | b : f << 16 | (b - 1));
      if (cursor.compare_exchange_weak(seen, next, std::memory_order_relaxed))
        return static_cast<int>(front ? f : b - 1);
    }
  };
  const auto run = [&](const std::pair<int, int>& part, int c) {
    const int size = chunk_of(part);
    range(part.first + c * size, std::min(part.second, part.first + (c + 1) * size));
  };
  const std::pair<int, int> mine = my_part(s, lo, hi, 1, t, threads);
  for (int c; (c = claim(t, mine, true)) >= 0;) run(mine, c);
  for (int d = 1; d < threads; ++d) {  // then the others', in turn
    const int q = (t + d) % threads;
    const std::pair<int, int> theirs = my_part(s, lo, hi, 1, q, threads);
    for (int c; (c = claim(q, theirs, false)) >= 0;) run(theirs, c);
  }
}

// Inside a parallel region: body(g) once for every g in [lo, hi), by the affinity schedule in
// chunks of 16 groups where shares apply (prepare_claims first), else by the tuning's; no
// barrier after.
template <class Body>
inline void for_groups(NlistState& s, int lo, int hi, Body&& body) {
  if (shares_apply(s, omp_get_num_threads())) {
    claim_chunks(s, lo, hi, 16, [&](int g0, int g1) {
      for (int g = g0; g < g1; ++g) body(g);
    });
    return;
  }
#pragma omp for schedule(runtime) nowait
  for (int g = lo; g < hi; ++g) body(g);
}

// Inside a parallel region, once every group has read the old velocities: collision's new
// velocities, staged in a[], into u, v, w over this thread's part of the fluid.
inline void commit_staged_velocities(NlistState& s) {
  const auto [lo, hi] =
      my_part(s, s.walls(), s.live, 8, omp_get_thread_num(), omp_get_num_threads());
  for (int k = lo; k < hi; ++k)
    if (s.type[k] == kFluid) s.u[k] = s.ax[k], s.v[k] = s.ay[k], s.w[k] = s.az[k];
}

}  // namespace
}  // namespace mps::nlist_schedule
