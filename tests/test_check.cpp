// mps check's comparison: every available variant agrees with aos_serial within the
// tolerances, and the tolerances flag injected faults (a dropped neighbour lane, a wrong
// neighbour, a missed particle) even when they strike a single particle in a single step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "harness/check.hpp"
#include "kernels/reference.hpp"
#include "tests/test_helpers.hpp"

namespace mps {
namespace {

struct Case {
  Params params;
  ParticleSet initial;
};
Case small_scene() {
  Scene s = test::reference_scene("hydrostatic");
  return {make_params(s), generate_particles(s)};
}

TEST(Check, EveryAvailableVariantAgreesAtOneAndTwoThreads) {
  const Case c = small_scene();
  const SolverChoice reference = resolve_choice("aos_serial", "", 1);
  const ParticleSet ref = run_steps(reference, c.params, c.initial, 20);
  int compared = 0;
  std::set<std::string> ran{"aos_serial"};
  test::each_runnable_at_one_and_two_threads(ran, [&](const test::Runnable& r, int threads) {
    const VariantInfo& v = r.v->info;
    for (const char* tuning : {"static", "dynamic,1", "guided"}) {
      const SolverChoice choice =
          resolve_choice(std::string(v.name), v.tunable ? tuning : "", threads, r.isa);
      const StateDifference d =
          compare_states(ref, run_steps(choice, c.params, c.initial, 20), c.params.l0);
      EXPECT_TRUE(within(d, CheckTolerances::for_steps(20, v.precision)))
          << choice.label() << ": pos " << d.position_l0 << " vel " << d.velocity << " prs "
          << d.pressure;
      ++compared;
      if (!v.tunable) break;
    }
  });
  EXPECT_GE(compared, 3);
  test::skip_unless_compared(ran);
}

// Runs `before` steps, applies the fault to the state, runs the rest, compares with the
// clean run: the comparison must fail.
StateDifference with_fault(long before, long total, void (*fault)(ParticleSet&, const Params&)) {
  const Case c = small_scene();
  const SolverChoice serial = resolve_choice("aos_serial", "", 1);
  const ParticleSet clean = run_steps(serial, c.params, c.initial, total);
  ParticleSet state = run_steps(serial, c.params, c.initial, before);
  fault(state, c.params);
  return compare_states(clean, run_steps(serial, c.params, state, total - before), c.params.l0);
}

// A central fluid particle and its neighbours (brute force).
int central_fluid(const ParticleSet& s) {
  int best = -1;
  double best_d = 1e300;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.type[i] == kFluid) {
      const double d =
          std::hypot(s.pos[3 * i] - 0.15, s.pos[3 * i + 1] - 0.1, s.pos[3 * i + 2] - 0.15);
      if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
  return best;
}

TEST(Check, FlagsADroppedViscosityLaneInOneStep) {
  // The viscosity term is the smallest contribution there is (nu = 1e-6): drop the median
  // neighbour's share of one particle's viscous acceleration for one step.
  auto drop = [](ParticleSet& s, const Params& p) {
    const int i = central_fluid(s);
    std::vector<std::pair<double, int>> shares;
    for (int j : reference::neighbours(s, i, p.re2)) {
      double r2 = 0, du2 = 0;
      for (int a = 0; a < 3; ++a) {
        r2 += std::pow(s.pos[3 * j + a] - s.pos[3 * i + a], 2);
        du2 += std::pow(s.vel[3 * j + a] - s.vel[3 * i + a], 2);
      }
      shares.push_back({std::sqrt(du2) * (p.re / std::sqrt(r2) - 1.0), j});
    }
    std::sort(shares.begin(), shares.end());
    const int j = shares[shares.size() / 2].second;
    const double w = p.re / std::sqrt(std::pow(s.pos[3 * j] - s.pos[3 * i], 2) +
                                      std::pow(s.pos[3 * j + 1] - s.pos[3 * i + 1], 2) +
                                      std::pow(s.pos[3 * j + 2] - s.pos[3 * i + 2], 2)) -
                     1.0;
    for (int a = 0; a < 3; ++a) {
      const double da = -p.A1 * (s.vel[3 * j + a] - s.vel[3 * i + a]) * w;
      s.vel[3 * i + a] += da * p.dt;
      s.pos[3 * i + a] += da * p.dt * p.dt;
    }
  };
  const StateDifference d = with_fault(10, 20, drop);
  EXPECT_FALSE(within(d, CheckTolerances{})) << "vel " << d.velocity << " pos " << d.position_l0;
}

TEST(Check, FlagsAWrongNeighbourInPressure) {
  // A candidate just beyond re counted as a neighbour of i adds w(1.02 re) = -0.02 to n_i.
  // Pressure is recomputed every step, so the wrong value acts through one gradient: apply
  // it as the gradient would, to a neighbour's velocity.
  auto through_gradient = [](ParticleSet& s, const Params& p) {
    const int i = central_fluid(s);
    const double dp = p.density * p.A2 * (1.0 / 1.02 - 1.0);
    for (int j : reference::neighbours(s, i, p.re2)) {
      if (s.type[j] != kFluid) continue;
      const double dz = s.pos[3 * i + 2] - s.pos[3 * j + 2];
      const double r2 = std::pow(s.pos[3 * i] - s.pos[3 * j], 2) +
                        std::pow(s.pos[3 * i + 1] - s.pos[3 * j + 1], 2) + dz * dz;
      s.vel[3 * j + 2] += p.A3 / p.density * dp * dz * (p.re / std::sqrt(r2) - 1.0) / r2 * p.dt;
      break;
    }
  };
  const StateDifference d = with_fault(10, 20, through_gradient);
  EXPECT_FALSE(within(d, CheckTolerances{})) << "vel " << d.velocity << " prs " << d.pressure;
}

TEST(Check, FlagsAMissedParticle) {
  // One fluid particle skipped by one update: it keeps last step's position.
  auto miss = [](ParticleSet& s, const Params& p) {
    const int i = central_fluid(s);
    for (int a = 0; a < 3; ++a) s.pos[3 * i + a] -= s.vel[3 * i + a] * p.dt;
  };
  const StateDifference d = with_fault(10, 20, miss);
  EXPECT_FALSE(within(d, CheckTolerances{})) << "pos " << d.position_l0;
}

TEST(Check, NanAndGhostDifferencesFail) {
  const Case c = small_scene();
  ParticleSet other = c.initial;
  EXPECT_TRUE(within(compare_states(c.initial, other, c.params.l0), CheckTolerances{}));
  other.type[5] = kGhost;
  EXPECT_FALSE(compare_states(c.initial, other, c.params.l0).ghosts_equal);
  other = c.initial;
  other.vel[100] = std::nan("");
  EXPECT_FALSE(within(compare_states(c.initial, other, c.params.l0), CheckTolerances{}));
}

}  // namespace
}  // namespace mps
