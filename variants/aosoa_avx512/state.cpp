// aosoa_avx512 state set-up (baseline code: runs before availability is known).
#include "variants/aosoa_avx512/state.hpp"

#include <algorithm>

namespace mps {

namespace {
int round_up(int n, int to) { return (n + to - 1) / to * to; }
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
  const std::size_t n = s.size();
  particle_bucket.assign(n, -1);
  slot_of.assign(n, -1);
  count.assign(params.buckets, 0);
  fill.assign(params.buckets, 0);
  overflows = 0;
  // Capacity from the scene's initial state: the fullest bucket, rounded up to whole groups.
  int fullest = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (s.type[i] != kGhost)
      fullest = std::max(fullest, ++count[bucket_of(params, s.pos[3 * i], s.pos[3 * i + 1], s.pos[3 * i + 2])]);
  std::fill(count.begin(), count.end(), 0);
  max_occupancy = fullest;
  allocate(requested_capacity_ > 0 ? requested_capacity_ : fullest);
}

std::vector<std::pair<std::string, double>> AosoaState::counters() const {
  return {{"bucket_capacity", capacity},
          {"bucket_overflows", static_cast<double>(overflows)},
          {"max_bucket_occupancy", max_occupancy}};
}

}  // namespace mps
