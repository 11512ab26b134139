// aosoa_avx512_float state: aosoa_avx512's layout in single precision, blocks of 16 lanes
// (x16 y16 z16). fp32 keeps the whole state in float (the AoS arrays hold float values);
// mixed keeps positions and velocities in double and stores each slot's position relative to
// its bucket's corner, so pair arithmetic never sees the tank's distance from the origin.
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/aligned.hpp"
#include "variants/common/fault.hpp"
#include "variants/common/float_mode.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

template <FloatMode M>
struct AosoaFloatState {
  static constexpr int kLanes = 16;
  static constexpr int kEmpty = -1;  // slot index of an empty slot (its data are 0)
  static constexpr int kLeft = -2;   // slot of a particle that became a ghost after relocation

  Params params;
  ParticleSet p;     // canonical AoS arrays; in fp32 every value in them is a float
  int capacity = 0;  // slots per bucket, a multiple of 16, grown on overflow
  long overflows = 0;
  int max_occupancy = 0;
  std::vector<int> particle_bucket, count, used, fill;
  // Bucket b, slot k (g = b * capacity + k): x at (g / 16) * 48 + g % 16, y 16 later, z 32
  // later; velocity alike; pressure one a slot. mixed: x - corner of bucket b.
  AlignedVector<float> block_pos, block_vel, block_prs;
  AlignedVector<int> slot_index;
  std::vector<int> slot_of;
  unsigned short lane_mask;  // 0xFFFF; see variants/common/fault.hpp

  AosoaFloatState(const Params& prm, const SolverOptions& o);
  void load(const ParticleSet& s);
  const ParticleSet& canonical() const { return p; }
  std::size_t size() const { return p.size(); }
  std::size_t ghost_count() const { return p.count(kGhost); }
  ParticleView view(std::size_t i) const { return view_of(p, i); }
  std::vector<std::pair<std::string, double>> counters() const;
  void allocate(int new_capacity);

  static std::size_t block_offset(long g) {
    return static_cast<std::size_t>(g / kLanes * 3 * kLanes + g % kLanes);
  }
  // The lower corner along axis a of the buckets with coordinate c on that axis.
  double corner_at(int c, int a) const {
    return params.domain_min[a] + (c - 1) * params.bucket_edge;
  }
  double corner(int b, int a) const {
    return corner_at(a == 0   ? b % params.nbx
                     : a == 1 ? b / params.nbx % params.nby
                              : b / params.nbxy,
                     a);
  }
  // What a slot of bucket b stores for coordinate x along axis a.
  float block_coordinate(double x, int b, int a) const {
    if constexpr (M == FloatMode::mixed)
      return static_cast<float>(x - corner(b, a));
    else
      return static_cast<float>(x);
  }

 private:
  int requested_capacity_;
};

}  // namespace mps
