// What the AoSoA states (the aosoa_avx512 family) hold whatever their lane count and
// element type T: the textbook AoS arrays every kernel keeps current, and each bucket's particles
// relocated into blocks of kLanes slots (x, y, z of one group of lanes stored one after another).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/aligned.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

template <class T, int Lanes>
struct AosoaSlots {
  static constexpr int kLanes = Lanes;
  static constexpr int kEmpty = -1;  // slot index of an empty slot (its data are 0)
  static constexpr int kLeft = -2;   // slot of a particle that became a ghost after relocation

  Params params;
  ParticleSet p;  // the AoS arrays every kernel keeps current
  // Slots per bucket, a multiple of kLanes; from the initial state (or the option), grown when a
  // bucket overflows.
  int capacity = 0;
  long overflows = 0;
  int max_occupancy = 0;
  std::vector<int> particle_bucket;  // bucket of each particle at the last build
  std::vector<int> count;            // particles in each bucket at the last build
  std::vector<int> used;             // slots each bucket filled at the last relocation
  std::vector<int> fill;             // relocation cursor per bucket
  // Bucket b, slot k (global slot g = b * capacity + k): group g / kLanes, lane g % kLanes;
  // x at (g / kLanes) * 3 kLanes + g % kLanes, y kLanes later, z 2 kLanes later. Velocity
  // alike; pressure one a slot.
  AlignedVector<T> block_pos, block_vel, block_prs;
  AlignedVector<int> slot_index;  // particle id of each slot, or kEmpty / kLeft
  std::vector<int> slot_of;       // global slot of each relocated particle, -1 if none

  explicit AosoaSlots(const Params& prm) : params(prm) {}
  const ParticleSet& canonical() const { return p; }
  std::size_t size() const { return p.size(); }
  std::size_t ghost_count() const { return p.count(kGhost); }
  ParticleView view(std::size_t i) const { return view_of(p, i); }
  // Reallocates the blocks for a new capacity, rounded up to whole groups (all slots empty).
  void allocate(int new_capacity) {
    capacity = (std::max(new_capacity, 1) + kLanes - 1) / kLanes * kLanes;
    const std::size_t slots = static_cast<std::size_t>(params.buckets) * capacity;
    block_pos.assign(3 * slots, T(0));
    block_vel.assign(3 * slots, T(0));
    block_prs.assign(slots, T(0));
    slot_index.assign(slots, kEmpty);
    used.assign(params.buckets, 0);
  }

  static std::size_t block_offset(long g) {
    return static_cast<std::size_t>(g / kLanes * 3 * kLanes + g % kLanes);
  }
};

}  // namespace mps
