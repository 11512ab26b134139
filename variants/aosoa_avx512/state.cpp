// aosoa_avx512 state set-up (baseline code: runs before availability is known).
#include "variants/aosoa_avx512/state.hpp"

#include <algorithm>

#include "variants/common/aosoa_blocks.hpp"

namespace mps {

namespace {
int round_up(int n, int to) {
  return (n + to - 1) / to * to;
}
}  // namespace

AosoaState::AosoaState(const Params& prm, const SolverOptions& o)
    : params(prm), lane_mask(simd_lane_mask()), requested_capacity_(o.bucket_capacity) {}

void AosoaState::allocate(int new_capacity) {
  capacity = round_up(std::max(new_capacity, 1), kLanes);
  const std::size_t slots = static_cast<std::size_t>(params.buckets) * capacity;
  block_pos.assign(3 * slots, 0.0);
  block_vel.assign(3 * slots, 0.0);
  block_prs.assign(slots, 0.0);
  slot_index.assign(slots, kEmpty);
  used.assign(params.buckets, 0);
}

void AosoaState::load(const ParticleSet& s) {
  p = s;
  prepare_slots(*this, requested_capacity_);
}

std::vector<std::pair<std::string, double>> AosoaState::counters() const {
  return slot_counters(*this);
}

}  // namespace mps
