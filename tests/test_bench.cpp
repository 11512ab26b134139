// The bench plan's default thread list and the cost-model counts behind its rates.
#include <gtest/gtest.h>

#include "harness/bench.hpp"
#include "harness/cost_model.hpp"
#include "kernels/reference.hpp"
#include "tests/test_helpers.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

TEST(Bench, DefaultThreadList) {
  EXPECT_EQ(default_thread_list(1), (std::vector<int>{1}));
  EXPECT_EQ(default_thread_list(2), (std::vector<int>{1, 2}));
  EXPECT_EQ(default_thread_list(6), (std::vector<int>{1, 2, 4, 6}));
  EXPECT_EQ(default_thread_list(32), (std::vector<int>{1, 2, 4, 8, 16, 32}));
}

TEST(CostModel, PairCountsMatchBruteForce) {
  reference::Cloud c = reference::make_cloud({.jitter = 0.3, .seed = 5});
  const auto counts = count_work(c.state, c.params);
  double fluid_pairs = 0, all_pairs = 0, fluid_collisions = 0;
  for (int i = 0; i < static_cast<int>(c.state.size()); ++i) {
    if (c.state.type[i] == kGhost) continue;
    const double n = reference::neighbours(c.state, i, c.params.re2).size();
    all_pairs += n;
    if (c.state.type[i] == kFluid) {
      fluid_pairs += n;
      fluid_collisions += reference::neighbours(c.state, i, c.params.rlim2).size();
    }
  }
  EXPECT_EQ(counts[index(Kernel::viscosity)].pairs, fluid_pairs);
  EXPECT_EQ(counts[index(Kernel::pressure)].pairs, all_pairs);
  EXPECT_EQ(counts[index(Kernel::pressure_gradient)].pairs, 2 * fluid_pairs);  // two passes
  EXPECT_EQ(counts[index(Kernel::collision)].pairs, fluid_collisions);
  EXPECT_GT(counts[index(Kernel::pressure)].candidates, all_pairs);
  EXPECT_EQ(counts[index(Kernel::update1)].particles, c.state.count(kFluid));
  EXPECT_GT(counts[index(Kernel::pressure_gradient)].flops(), counts[index(Kernel::viscosity)].flops());
}

}  // namespace
}  // namespace mps

namespace mps {
namespace {

// Kernel benchmarks repeat a kernel on one state: restoring a snapshot (or nothing, for the
// kernels that recompute their output from unchanged inputs) must give the same result again.
TEST(KernelBenchmarks, RepeatedKernelsDoNotDrift) {
  Scene scene = test::reference_scene("hydrostatic");
  const Params params = make_params(scene);
  const ParticleSet initial = generate_particles(scene);
  for (const test::Runnable& r : test::runnable_variants()) {
    const VariantEntry& v = *r.v;
    auto solver = v.make(params, SolverOptions{2, v.info.tunable ? kDefaultTuning : kSerialTuning, 0, r.isa});
    solver->load(initial);
    for (int step = 0; step < 5; ++step)
      for (Kernel k : kStepKernels) solver->run(k);
    for (Kernel k : kStepKernels) {
      const auto snapshot = solver->clone();
      solver->run(k);
      const ParticleSet first = solver->canonical();
      const bool drifts = k == Kernel::update1 || k == Kernel::collision || k == Kernel::update2;
      if (drifts) solver->assign(*snapshot);
      solver->run(k);
      EXPECT_EQ(checksum(solver->canonical()), checksum(first)) << r.name() << " " << name(k);
      // update1 moves particles again when repeated: the snapshot really is needed. (update2
      // repeated adds a zeroed acceleration, so it must be restored to keep its real input.)
      if (k == Kernel::update1) {
        solver->assign(*snapshot);
        solver->run(k);
        solver->run(k);
        EXPECT_NE(checksum(solver->canonical()), checksum(first)) << r.name() << " " << name(k);
      }
      solver->assign(*snapshot);
      solver->run(k);  // leave the state one kernel further, as in a step
    }
  }
}

}  // namespace
}  // namespace mps
