// aosoa_avx512 state: the textbook AoS arrays, plus every bucket's particles relocated each
// step into AoSoA blocks of 8 (x8 y8 z8, for positions and velocities), as in the paper.
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/aligned.hpp"
#include "variants/common/fault.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

struct AosoaState {
  static constexpr int kLanes = 8;
  static constexpr int kEmpty = -1;  // slot index of an empty slot (its data are 0)
  static constexpr int kLeft = -2;   // slot of a particle that became a ghost after relocation

  Params params;
  ParticleSet p;  // the AoS arrays every kernel keeps current
  // Slots per bucket, a multiple of 8; from the initial state (or the option), grown when a
  // bucket overflows.
  int capacity = 0;
  long overflows = 0;
  int max_occupancy = 0;
  std::vector<int> particle_bucket;  // bucket of each particle at the last build
  std::vector<int> count;            // particles in each bucket at the last build
  std::vector<int> used;             // slots each bucket filled at the last relocation
  std::vector<int> fill;             // relocation cursor per bucket
  // Bucket b, slot k (global slot g = b * capacity + k): group g / 8, lane g % 8;
  // x at (g / 8) * 24 + g % 8, y 8 later, z 16 later. Velocity alike; pressure one a slot.
  AlignedVector<double> block_pos, block_vel, block_prs;
  AlignedVector<int> slot_index;  // particle id of each slot, or kEmpty / kLeft
  std::vector<int> slot_of;       // global slot of each relocated particle, -1 if none
  unsigned char lane_mask;        // 0xFF; see variants/common/fault.hpp

  AosoaState(const Params& prm, const SolverOptions& o);
  void load(const ParticleSet& s);
  const ParticleSet& canonical() const { return p; }
  std::size_t size() const { return p.size(); }
  std::size_t ghost_count() const { return p.count(kGhost); }
  ParticleView view(std::size_t i) const { return view_of(p, i); }
  std::vector<std::pair<std::string, double>> counters() const;
  // Reallocates the blocks for a new capacity (all slots empty).
  void allocate(int new_capacity);

  static std::size_t block_offset(long g) {
    return static_cast<std::size_t>(g / kLanes * 3 * kLanes + g % kLanes);
  }
  // What a slot stores for coordinate x (absolute, in double).
  static double block_coordinate(double x, int /*bucket*/, int /*axis*/) { return x; }

 private:
  int requested_capacity_;
};

}  // namespace mps
