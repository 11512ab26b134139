// Phase rows (sort, list_build): their time is taken out of the calling kernel's row, nested
// phases out of their parent's, and every variant's rows add up to the same work.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "harness/kernel_timer.hpp"
#include "kernels/parallel_region.hpp"
#include "kernels/phase.hpp"
#include "kernels/reference.hpp"
#include "test_helpers.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

using namespace std::chrono_literals;

// A solver whose kernel does nothing itself but sleep inside two nested phases.
class NestedPhases final : public Solver {
 public:
  void load(const ParticleSet&) override {}
  const ParticleSet& canonical() override { return state_; }
  void run(Kernel) override {
    const Phase sort(Kernel::sort);
    std::this_thread::sleep_for(30ms);
    const Phase list(Kernel::list_build);
    std::this_thread::sleep_for(30ms);
  }
  std::optional<Instability> check_stability() const override { return std::nullopt; }
  std::size_t ghost_count() const override { return 0; }
  std::unique_ptr<Solver> clone() const override { return std::make_unique<NestedPhases>(); }
  void assign(const Solver&) override {}

 private:
  ParticleSet state_;
};

TEST(Phases, TimeMovesFromTheCallingKernelToEachPhase) {
  NestedPhases solver;
  KernelTimes times;
  timed_run(solver, Kernel::update1, times);
  EXPECT_EQ(times.calls[index(Kernel::update1)], 1);
  EXPECT_EQ(times.calls[index(Kernel::sort)], 1);
  EXPECT_EQ(times.calls[index(Kernel::list_build)], 1);
  // Each phase at least its own sleep; the kernel none of them (its own work is nothing, so
  // well under one sleep whatever the machine's load: counted whole it would be 60 ms).
  EXPECT_GE(times.seconds[index(Kernel::sort)], 0.030);
  EXPECT_GE(times.seconds[index(Kernel::list_build)], 0.030);
  EXPECT_LT(times.seconds[index(Kernel::update1)], 0.025);
  // The inner phase is not also counted in its parent: the parent's row is its own sleep, not
  // both (60 ms).
  EXPECT_LT(times.seconds[index(Kernel::sort)], 0.055);
}

TEST(Phases, NoListenerOutsideATimedCall) {
  NestedPhases solver;
  solver.run(Kernel::update1);  // untimed: the phases find no listener and do nothing
  EXPECT_EQ(phase_listener(), nullptr);
  KernelTimes times;
  timed_run(solver, Kernel::update1, times);
  EXPECT_EQ(phase_listener(), nullptr);  // restored after the call
}

// A few steps of a particle cloud: the list variants sort and build lists in rows of their
// own; a variant without lists leaves both phase rows at zero calls, and one rank exchanges
// nothing.
TEST(Phases, ListVariantsTimeSortAndListBuildInTheirOwnRows) {
  const reference::Cloud cloud = reference::make_cloud({.jitter = 0.2, .speed = 1.0, .seed = 5});
  for (const auto& v : variants()) {
    if (!v.availability().available) continue;
    auto solver = v.make(cloud.params, {});
    solver->load(cloud.state);
    KernelTimes times;
    for (int step = 0; step < 3; ++step)
      for (Kernel k : kStepKernels) timed_run(*solver, k, times);
    const bool lists = std::string_view(v.info.layout).find("list") != std::string_view::npos;
    SCOPED_TRACE(std::string(v.info.name));
    // exchange is a hybrid MPI variant's, and only at more than one rank: this process is one.
    for (const auto& k : kKernels)
      if (k.phase)
        EXPECT_EQ(times.calls[index(k.id)] > 0, lists && k.id != Kernel::exchange) << k.name;
    for (Kernel k : kStepKernels) EXPECT_EQ(times.calls[index(k)], 3);
  }
}

// A solver whose kernel sleeps 20 ms serially and 30 ms in a parallel region, then in a phase
// 30 ms in a region and 20 ms outside; or throws from inside a region.
class TimedRegions final : public Solver {
 public:
  explicit TimedRegions(bool throws = false) : throws_(throws) {}
  void load(const ParticleSet&) override {}
  const ParticleSet& canonical() override { return state_; }
  void run(Kernel) override {
    std::this_thread::sleep_for(20ms);
    region(30ms);
    const Phase sort(Kernel::sort);
    region(30ms);
    std::this_thread::sleep_for(20ms);
  }
  std::optional<Instability> check_stability() const override { return std::nullopt; }
  std::size_t ghost_count() const override { return 0; }
  std::unique_ptr<Solver> clone() const override { return std::make_unique<TimedRegions>(); }
  void assign(const Solver&) override {}

 private:
  void region(std::chrono::milliseconds how_long) {
    const ParallelRegionTimer timed;
    if (throws_) throw std::runtime_error("a kernel failing inside a region");
#pragma omp parallel num_threads(2)
    {
      if (omp_get_thread_num() == 0) std::this_thread::sleep_for(how_long);
      const ParallelRegionTimer nested;  // inside a region: times nothing of its own
    }
  }
  bool throws_;
  ParticleSet state_;
};

TEST(Phases, ParallelRegionsCountInTheKernelOrPhaseTheyRunIn) {
  TimedRegions solver;
  KernelTimes times;
  timed_run(solver, Kernel::update1, times);
  const double kernel = times.seconds[index(Kernel::update1)],
               kernel_parallel = times.parallel[index(Kernel::update1)];
  const double sort = times.seconds[index(Kernel::sort)],
               sort_parallel = times.parallel[index(Kernel::sort)];
  // Each region at least its sleep; the serial sleep left out of it. A region counted twice
  // (the nested timer's too) would leave less than the serial sleep outside, however slow the
  // threads start (under qemu a region's start-up alone takes tens of milliseconds).
  EXPECT_GE(kernel_parallel, 0.030);
  EXPECT_GE(kernel - kernel_parallel, 0.020);
  EXPECT_GE(sort_parallel, 0.030);
  EXPECT_GE(sort - sort_parallel, 0.020);
  EXPECT_EQ(parallel_region_listener(), nullptr);
  EXPECT_EQ(phase_listener(), nullptr);
}

TEST(Phases, ListenersAreRestoredWhenAKernelThrows) {
  TimedRegions solver(true);
  KernelTimes times;
  EXPECT_THROW(timed_run(solver, Kernel::update1, times), std::runtime_error);
  EXPECT_EQ(parallel_region_listener(), nullptr);
  EXPECT_EQ(phase_listener(), nullptr);
}

// The variants that time their regions time every one their kernels run: at one thread the
// walks are all but wholly parallel, and no kernel's regions exceed the kernel's time.
TEST(Phases, VariantsThatTimeRegionsFindTheirWalksParallel) {
  const reference::Cloud cloud = reference::make_cloud({.jitter = 0.2, .speed = 1.0, .seed = 5});
  int timed = 0;
  for (const auto& v : variants()) {
    if (!v.info.times_parallel_regions || !v.availability().available) continue;
    ++timed;
    SCOPED_TRACE(std::string(v.info.name));
    omp_set_num_threads(1);
    auto solver = v.make(cloud.params, {});
    solver->load(cloud.state);
    KernelTimes times;
    for (int step = 0; step < 5; ++step)
      for (Kernel k : kStepKernels) timed_run(*solver, k, times);
    for (const auto& k : kKernels)
      EXPECT_LE(times.parallel[index(k.id)], times.seconds[index(k.id)] + 1e-6) << k.name;
    for (Kernel k : {Kernel::viscosity, Kernel::collision, Kernel::pressure_gradient})
      EXPECT_GE(times.parallel[index(k)], 0.5 * times.seconds[index(k)]) << kKernels[index(k)].name;
  }
  EXPECT_GE(timed, 1);
}

}  // namespace
}  // namespace mps
