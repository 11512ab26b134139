// What the AoSoA layouts (the aosoa_avx512 family) share whatever their lane count
// and element type: slots from the initial state, the bucket counts, the relocation of the
// paper's Figure 3. A State provides params, p, the per-bucket and per-slot arrays, kLanes,
// kEmpty, allocate(), block_offset(g) and block_coordinate(x, bucket, axis). Internal linkage:
// included by AVX-512 translation units too.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/table_solver.hpp"
#include "variants/solver.hpp"

namespace mps {
namespace {

// After load: per-particle and per-bucket arrays sized, capacity from the fullest bucket of
// the state (rounded up to whole groups by allocate) unless one was requested.
template <class State>
void prepare_slots(State& st, int requested_capacity) {
  const std::size_t n = st.p.size();
  st.particle_bucket.assign(n, -1);
  st.slot_of.assign(n, -1);
  st.count.assign(st.params.buckets, 0);
  st.fill.assign(st.params.buckets, 0);
  st.overflows = 0;
  int fullest = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (st.p.type[i] != kGhost)
      fullest = std::max(fullest, ++st.count[bucket_of(st.params, st.p.pos[3 * i],
                                                       st.p.pos[3 * i + 1], st.p.pos[3 * i + 2])]);
  std::fill(st.count.begin(), st.count.end(), 0);
  st.max_occupancy = fullest;
  st.allocate(requested_capacity > 0 ? requested_capacity : fullest);
}

// The bucket build: each particle's bucket and every bucket's count; a bucket fuller than the
// capacity grows the blocks (counted, reported) instead of overrunning them.
template <class State>
void count_into_buckets(State& s) {
  const int n = static_cast<int>(s.size());
  const double* pos = s.p.pos.data();
  std::fill(s.count.begin(), s.count.end(), 0);
  int fullest = 0;
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) continue;
    const int b = bucket_of(s.params, pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    s.particle_bucket[i] = b;
    fullest = std::max(fullest, ++s.count[b]);
  }
  s.max_occupancy = std::max(s.max_occupancy, fullest);
  if (fullest > s.capacity) {
    ++s.overflows;
    s.allocate(fullest + State::kLanes);  // one spare group of headroom
  }
}

// The relocation: slots filled last step beyond this step's count become empty (0 and -1);
// then each non-ghost particle, in id order, takes the next slot of its bucket: index,
// position (as block_coordinate stores it), velocity and pressure in the blocks' type.
template <class State>
void relocate_into_blocks(State& s) {
  using T = typename std::decay_t<decltype(s.block_pos)>::value_type;
  constexpr int L = State::kLanes;
  for (int b = 0; b < s.params.buckets; ++b)
    for (int k = s.count[b]; k < s.used[b]; ++k) {
      const long g = static_cast<long>(b) * s.capacity + k;
      const std::size_t off = State::block_offset(g);
      for (int c = 0; c < 3; ++c) s.block_pos[off + L * c] = s.block_vel[off + L * c] = T(0);
      s.block_prs[g] = T(0);
      s.slot_index[g] = State::kEmpty;
    }
  std::fill(s.fill.begin(), s.fill.end(), 0);
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) {
      s.slot_of[i] = -1;
      continue;
    }
    const int b = s.particle_bucket[i];
    const long g = static_cast<long>(b) * s.capacity + s.fill[b]++;
    const std::size_t off = State::block_offset(g);
    for (int c = 0; c < 3; ++c) {
      s.block_pos[off + L * c] = s.block_coordinate(s.p.pos[3 * i + c], b, c);
      s.block_vel[off + L * c] = static_cast<T>(s.p.vel[3 * i + c]);
    }
    s.block_prs[g] = static_cast<T>(s.p.prs[i]);
    s.slot_index[g] = i;
    s.slot_of[i] = static_cast<int>(g);
  }
  std::copy(s.count.begin(), s.count.end(), s.used.begin());
}

template <class State>
std::vector<std::pair<std::string, double>> slot_counters(const State& s) {
  return {{"bucket_capacity", s.capacity},
          {"bucket_overflows", static_cast<double>(s.overflows)},
          {"max_bucket_occupancy", s.max_occupancy}};
}

// What the AoSoA variants' registry entries say of the kernels they do not vectorise.
inline constexpr std::array<KernelNote, 4> kAosoaNotes{{
    {Kernel::bucket, "serial: bucket of each particle and counts"},
    {Kernel::relocate, "serial, as the paper's Figure 3"},
    {Kernel::update1, "plain per-particle loop, mirrored into the slots"},
    {Kernel::update2, "plain per-particle loop, mirrored into the slots"},
}};

}  // namespace
}  // namespace mps
