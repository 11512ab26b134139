// aosoa_avx512 state set-up (baseline code: runs before availability is known).
#include "variants/aosoa_avx512/state.hpp"

#include "variants/common/aosoa_blocks.hpp"

namespace mps {

AosoaState::AosoaState(const Params& prm, const SolverOptions& o)
    : AosoaSlots<double, 8>(prm),
      lane_mask(simd_lane_mask()),
      requested_capacity_(o.bucket_capacity) {}

void AosoaState::load(const ParticleSet& s) {
  p = s;
  prepare_slots(*this, requested_capacity_);
}

std::vector<std::pair<std::string, double>> AosoaState::counters() const {
  return slot_counters(*this);
}

}  // namespace mps
