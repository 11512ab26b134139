// The time-step loop: stability guard, interruption, output series, determinism, fixed walls.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/simulation.hpp"
#include "kernels/particles.hpp"
#include "tests/test_helpers.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

namespace fs = std::filesystem;

struct Loaded {
  Scene scene;
  Params params;
  std::unique_ptr<Solver> solver;
};
Loaded load_scene_solver(const char* name, double dt = 0) {
  Loaded s{test::reference_scene(name), {}, {}};
  if (dt > 0) s.scene.dt = dt;
  s.params = make_params(s.scene);
  s.solver = find_variant("aos_serial")->make(s.params, {});
  s.solver->load(generate_particles(s.scene));
  return s;
}

fs::path temp_dir(const char* name) {
  fs::path d = fs::temp_directory_path() /
               ("mps_test_" + std::string(name) + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Ten times the textbook's dt (acoustic Courant 5.5): a particle outruns the sound speed.
// A hundred times: the fluid is thrown out of the domain within one step.
TEST(StabilityGuard, AbsurdTimeStepsStopWithAReason) {
  for (auto [dt, reason] : {std::pair{0.005, "exceeds the sound speed"},
                            std::pair{0.05, "left the domain in one step"}}) {
    SCOPED_TRACE(dt);
    Loaded s = load_scene_solver("hydrostatic", dt);
    fs::path dir = temp_dir("guard");
    RunSettings cfg;
    cfg.steps = 50;
    cfg.output_dir = dir;
    RunResult r = run_simulation(*s.solver, s.params, cfg);
    ASSERT_TRUE(r.instability.has_value());
    EXPECT_LT(r.unstable_step, 10);
    EXPECT_EQ(r.steps_done, r.unstable_step - 1);
    EXPECT_NE(r.instability->reason.find(reason), std::string::npos) << r.instability->reason;
    EXPECT_TRUE(fs::exists(r.unstable_file));
    EXPECT_EQ(r.unstable_file.parent_path(), dir);
    fs::remove_all(dir);
  }
}

TEST(StabilityGuard, DetectsNonFiniteValues) {
  Loaded s = load_scene_solver("hydrostatic");
  ParticleSet p = s.solver->canonical();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == kFluid) {
      p.vel[3 * i + 1] = std::nan("");
      s.solver->load(p);
      auto bad = s.solver->check_stability();
      ASSERT_TRUE(bad.has_value());
      EXPECT_EQ(bad->particle, static_cast<long>(i));
      EXPECT_NE(bad->reason.find("not finite"), std::string::npos);
      break;
    }
}

TEST(StabilityGuard, TextbookStepIsStable) {
  Loaded s = load_scene_solver("textbook_19136");
  RunSettings cfg;
  cfg.steps = 20;
  RunResult r = run_simulation(*s.solver, s.params, cfg);
  EXPECT_FALSE(r.instability.has_value());
  EXPECT_EQ(r.steps_done, 20);
  EXPECT_EQ(r.kernels.calls[index(Kernel::pressure_output)], 0);  // no output requested
  for (Kernel k : kStepKernels) EXPECT_EQ(r.kernels.calls[index(k)], 20) << name(k);
}

TEST(Simulation, StopFlagEndsAfterTheCurrentStep) {
  Loaded s = load_scene_solver("hydrostatic");
  std::atomic<bool> stop{false};
  RunSettings cfg;
  cfg.steps = 100;
  cfg.stop = &stop;
  cfg.after_step = [&](long step, double, Solver&) { stop = step == 7; };
  RunResult r = run_simulation(*s.solver, s.params, cfg);
  EXPECT_TRUE(r.interrupted);
  EXPECT_EQ(r.steps_done, 7);
}

TEST(Simulation, OutputStepsRunPressureOutputAndWriteTheSeries) {
  Loaded s = load_scene_solver("hydrostatic");
  fs::path dir = temp_dir("series");
  RunSettings cfg;
  cfg.steps = 20;
  cfg.output_every = 10;
  cfg.output_dir = dir;
  cfg.output_stem = "h";
  RunResult r = run_simulation(*s.solver, s.params, cfg);
  EXPECT_EQ(r.kernels.calls[index(Kernel::pressure_output)], 2);
  EXPECT_TRUE(fs::exists(dir / "h.pvd"));
  for (const char* f : {"h_000000.vtu", "h_000010.vtu", "h_000020.vtu"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  std::ifstream in(dir / "h.pvd");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("timestep=\"0.01\""), std::string::npos) << ss.str();
  fs::remove_all(dir);
}

TEST(Simulation, DeterministicAndWallsStayFixed) {
  Loaded a = load_scene_solver("textbook_19136"), b = load_scene_solver("textbook_19136");
  const ParticleSet initial = a.solver->canonical();
  RunSettings cfg;
  cfg.steps = 15;
  RunResult ra = run_simulation(*a.solver, a.params, cfg);
  RunResult rb = run_simulation(*b.solver, b.params, cfg);
  EXPECT_EQ(ra.checksum, rb.checksum);
  EXPECT_NE(ra.checksum, checksum(initial));
  const ParticleSet& p = a.solver->canonical();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.type[i] == kWall) {
      ASSERT_EQ(p.pos[3 * i + 2], initial.pos[3 * i + 2]);
      ASSERT_EQ(p.vel[3 * i], 0.0);
    }
}

}  // namespace
}  // namespace mps
