// The run plan (bench and check alike), the default thread list, and the cost-model counts
// behind the bench's rates.
#include <gtest/gtest.h>

#include <algorithm>

#include "harness/bench.hpp"
#include "harness/cost_model.hpp"
#include "harness/plan.hpp"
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

// Repeats round-robin over the configurations; a serial variant once, at 1 thread, whatever
// the thread list.
TEST(Plan, ExpandsVariantsTuningsThreadsAndRepeats) {
  PlanRequest q;
  q.variants = {"aos_serial", "aos_omp"};
  q.tunings = {"static", "dynamic,64"};
  q.threads = {1, 2};
  q.repeats = 2;
  const Plan plan = make_plan(q);
  std::vector<std::string> labels;
  for (const SolverChoice& c : plan.configurations) labels.push_back(c.label());
  std::vector<std::string> sorted = labels;  // the variants come in the registry's order
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted,
            (std::vector<std::string>{"aos_omp/dynamic,64/threads:1",
                                      "aos_omp/dynamic,64/threads:2", "aos_omp/static/threads:1",
                                      "aos_omp/static/threads:2", "aos_serial/none/threads:1"}));
  ASSERT_EQ(plan.runs.size(), 2 * labels.size());
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    EXPECT_EQ(plan.runs[i].repeat, static_cast<int>(i / labels.size()));
    EXPECT_EQ(plan.runs[i].choice.label(), labels[i % labels.size()]);
  }
}

TEST(Plan, DefaultsDifferForBenchAndCheck) {
  PlanRequest bench;
  bench.variants = {"aos_omp"};
  bench.threads = {2};
  const Plan one = make_plan(bench);
  ASSERT_EQ(one.configurations.size(), 1u);
  EXPECT_EQ(one.configurations[0].tuning.name(),
            default_tuning_of(find_variant("aos_omp")->info).name());
  PlanRequest check = bench;
  check.every_tuning_by_default = true;
  EXPECT_EQ(make_plan(check).configurations.size(), tunings_of(*find_variant("aos_omp")).size());
  check.tunings = {"default"};  // each variant's own, in check too
  const Plan own = make_plan(check);
  ASSERT_EQ(own.configurations.size(), 1u);
  EXPECT_EQ(own.configurations[0].tuning.name(), one.configurations[0].tuning.name());
}

TEST(Plan, RefusesUnknownNames) {
  PlanRequest q;
  q.threads = {1};
  q.variants = {"no_such_variant"};
  EXPECT_THROW(make_plan(q), BadInput);
  q.variants = {};
  q.tunings = {"dynamic,65"};
  EXPECT_THROW(make_plan(q), BadInput);
  q.tunings = {"none"};  // the serial variants' own, not a schedule to ask for
  EXPECT_THROW(make_plan(q), BadInput);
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
  EXPECT_GT(counts[index(Kernel::pressure_gradient)].flops(),
            counts[index(Kernel::viscosity)].flops());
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
    auto solver =
        v.make(params, SolverOptions{2, v.info.tunable ? kDefaultTuning : kSerialTuning, 0, r.isa});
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
