// aosoa_avx512 state set-up, double and float (baseline code: runs before availability is known).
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

template <FloatMode M>
AosoaFloatState<M>::AosoaFloatState(const Params& prm, const SolverOptions& o)
    : AosoaSlots<float, 16>(prm),
      lane_mask(simd_lane_mask16()),
      requested_capacity_(o.bucket_capacity) {}

template <FloatMode M>
void AosoaFloatState<M>::load(const ParticleSet& s) {
  p = s;
  // fp32 stores the state in float from the start: round everything once.
  if constexpr (M == FloatMode::fp32)
    for (auto* v : {&p.pos, &p.vel, &p.acc, &p.prs})
      for (double& x : *v) x = static_cast<float>(x);
  prepare_slots(*this, requested_capacity_);
}

template <FloatMode M>
std::vector<std::pair<std::string, double>> AosoaFloatState<M>::counters() const {
  return slot_counters(*this);
}

template struct AosoaFloatState<FloatMode::fp32>;
template struct AosoaFloatState<FloatMode::mixed>;

}  // namespace mps
