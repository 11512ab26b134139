// mps check: every variant, tuning and thread count against aos_serial from the same state.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "harness/choice.hpp"
#include "kernels/particles.hpp"

namespace mps {

struct StateDifference {
  double position_l0 = 0;  // largest |x - x_ref| / l0
  double velocity = 0;     // largest |u - u_ref| / largest |u_ref|
  double pressure = 0;     // largest |P - P_ref| / largest |P_ref|
  bool ghosts_equal = true;
  std::uint64_t checksum = 0;  // of the compared state, in particle-id order
};

// Summation order differs between variants (8 lanes, then a tree), so states differ by
// round-off that grows a little each step: after 20 steps of dambreak_41352 about 2e-14 l0 in
// position, 4e-13 in velocity and 1e-12 in pressure. The bounds sit 20-100x above that and
// below the effect of one dropped neighbour lane in one particle's viscosity in one step (the
// smallest term of the scheme: 3e-12 l0 and 9e-11 in velocity), which tests/test_check.cpp
// injects together with a wrong neighbour and a missed particle, and must see flagged.
// For runs longer than 20 steps the bounds grow in proportion (round-off accumulates).
// Variants whose pair arithmetic is float (fp32, mixed) round 2^29 times more coarsely; their
// bounds are the same bounds scaled by that ratio, which keeps the same margin over their
// round-off (after 20 steps fp32 differs by 1.8e-5 l0, 5.7e-4, 7.1e-4; mixed by 1.1e-6 l0,
// 3.9e-5, 1.1e-4) and still fails a dropped lane by orders of magnitude.
double precision_scale(std::string_view precision);

// Kernel against brute force (one kernel, or a few steps): 1e-12 of the field's scale in
// fp64, scaled as above.
inline double kernel_tolerance(std::string_view precision) {
  return 1e-12 * precision_scale(precision);
}

struct CheckTolerances {
  double position_l0 = 1e-12;
  double velocity = 1e-11;
  double pressure = 1e-10;
  static CheckTolerances for_steps(long steps, std::string_view precision = "fp64") {
    const double f = (steps > 20 ? steps / 20.0 : 1.0) * precision_scale(precision);
    CheckTolerances t;
    t.position_l0 *= f, t.velocity *= f, t.pressure *= f;
    return t;
  }
};

StateDifference compare_states(const ParticleSet& reference, const ParticleSet& state, double l0);
bool within(const StateDifference& d, const CheckTolerances& t);

// Runs `steps` whole steps (no output) and returns the final canonical state.
ParticleSet run_steps(const SolverChoice& choice, const Params& params, const ParticleSet& initial,
                      long steps, int bucket_capacity = 0,
                      std::vector<std::pair<std::string, double>>* counters = nullptr);

}  // namespace mps
