// soa_avx512 state: one array per component (x[], y[], z[], u[], ...) and a cell list.
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/fault.hpp"
#include "variants/common/soa_state.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

struct SoaState : SoaArrays {
  unsigned char lane_mask;  // 0xFF; see variants/common/fault.hpp

  SoaState(const Params& prm, const SolverOptions&) : SoaArrays(prm), lane_mask(simd_lane_mask()) {}
  void load(const ParticleSet& s);
  void store_pressure(std::size_t i, double value) { p[i] = value; }
  void mirror(std::size_t) {}  // no copies to refresh: the kernels gather these arrays
};

}  // namespace mps
