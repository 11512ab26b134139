// Counting candidates and in-range pairs with the textbook's bucket walk.
#include "harness/cost_model.hpp"

#include <algorithm>

#include "kernels/dry_walls.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps {

double KernelCounts::flops() const {
  // The table's per-candidate and per-pair flops cover all passes of a distinct pair;
  // candidates and pairs here count every pass.
  const CostModel& c = info(kernel).cost;
  const double passes = std::max(c.neighbour_passes, 1);
  return candidates / passes * c.flops_per_candidate + pairs / passes * c.flops_per_pair +
         particles * c.flops_per_particle;
}

double KernelCounts::bytes() const {
  const CostModel& c = info(kernel).cost;
  const double passes = std::max(c.neighbour_passes, 1);
  return candidates / passes * c.bytes_per_candidate + particles * c.bytes_per_particle;
}

std::array<KernelCounts, kKernelCount> count_work(const ParticleSet& state, const Params& p) {
  AosState s(p, SolverOptions{});
  s.load(state);
  aos::build_buckets(s);  // the textbook's linked lists, walked as the reference walks them
  // Per target set (fluid, non-ghost, non-ghost less skipped dry walls): particles,
  // candidates, pairs within re and rlim.
  double n[3] = {0, 0, 0}, cand[3] = {0, 0, 0}, in_re[3] = {0, 0, 0}, in_rlim[3] = {0, 0, 0};
  const int count = static_cast<int>(state.size());
  const double* pos = state.pos.data();
  const auto wet = wet_buckets_if_skipping(p, count, state.type.data(), pos, pos + 1, pos + 2, 3);
  for (int i = 0; i < count; ++i) {
    if (state.type[i] == kGhost) continue;
    const double* x = &state.pos[3 * i];
    const bool dry = dry_wall(p, wet, state.type[i], x[0], x[1], x[2]);
    double c = 0, re = 0, rl = 0;
    for_each_candidate(s, x[0], x[1], x[2], [&](int j) {
      ++c;
      if (j == i || state.type[j] == kGhost) return;
      const double* y = &state.pos[3 * j];
      const double d2 = (y[0] - x[0]) * (y[0] - x[0]) + (y[1] - x[1]) * (y[1] - x[1]) +
                        (y[2] - x[2]) * (y[2] - x[2]);
      re += d2 < p.re2;
      rl += d2 < p.rlim2;
    });
    for (int set = 0; set < 3; ++set)
      if ((set == 0 && state.type[i] == kFluid) || set == 1 || (set == 2 && !dry))
        n[set] += 1, cand[set] += c, in_re[set] += re, in_rlim[set] += rl;
  }
  std::array<KernelCounts, kKernelCount> out{};
  for (const auto& k : kKernels) {
    KernelCounts& o = out[index(k.id)];
    o.kernel = k.id;
    const int set = k.cost.targets == Targets::fluid           ? 0
                    : k.cost.targets == Targets::non_ghost_wet ? 2
                                                               : 1;
    o.particles = n[set];
    if (k.cost.radius == Radius::none) continue;
    o.candidates = cand[set] * k.cost.neighbour_passes;
    o.pairs =
        (k.cost.radius == Radius::collision ? in_rlim[set] : in_re[set]) * k.cost.neighbour_passes;
  }
  return out;
}

}  // namespace mps
