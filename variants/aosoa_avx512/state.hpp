// aosoa_avx512 state: the textbook AoS arrays, plus every bucket's particles relocated each
// step into AoSoA blocks of 8 (x8 y8 z8, for positions and velocities), as in the paper.
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/aosoa_state.hpp"
#include "variants/common/fault.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

struct AosoaState : AosoaSlots<double, 8> {
  unsigned char lane_mask;  // 0xFF; see variants/common/fault.hpp

  AosoaState(const Params& prm, const SolverOptions& o);
  void load(const ParticleSet& s);
  std::vector<std::pair<std::string, double>> counters() const;
  // What a slot stores for coordinate x (absolute, in double).
  static double block_coordinate(double x, int /*bucket*/, int /*axis*/) { return x; }

 private:
  int requested_capacity_;
};

}  // namespace mps
