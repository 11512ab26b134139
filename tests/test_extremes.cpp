// Stability at the extremes: the guard catches blow-ups early; analytic free fall; degenerate
// scenes (crowded bucket, no fluid, one particle, particles on bucket and domain boundaries,
// particles leaving through every face) on which every variant stays finite and agrees with
// aos_serial; scene terms switched off are not run.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "harness/check.hpp"
#include "harness/cost_model.hpp"
#include "harness/simulation.hpp"
#include "tests/test_helpers.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

struct Case {
  Params params;
  ParticleSet state;
};

// An empty box [0, 10 l0]^3 (domain box), textbook physics, l0 = 0.02 m.
Params box_params(double dt = 5e-4) {
  const double l0 = 0.02;
  return make_params(Physics{}, l0, dt, {0.0, 0.0, 0.0}, {10 * l0, 10 * l0, 10 * l0});
}

void add(ParticleSet& s, int type, double x, double y, double z, double u = 0, double v = 0,
         double w = 0) {
  s.type.push_back(type);
  s.pos.insert(s.pos.end(), {x, y, z});
  s.vel.insert(s.vel.end(), {u, v, w});
  s.acc.insert(s.acc.end(), {0.0, 0.0, 0.0});
  s.prs.push_back(0.0);
}

bool all_finite(const ParticleSet& s) {
  for (const std::vector<double>* f : {&s.pos, &s.vel, &s.prs})
    for (double x : *f)
      if (!std::isfinite(x)) return false;
  return true;
}

// Every available variant, at 1 and 2 threads (and with 8 AoSoA slots a bucket, which forces
// the overflow path), against aos_serial after `steps` steps.
void expect_all_variants_agree(const Case& c, long steps, const char* what) {
  const ParticleSet ref = run_steps(resolve_choice("aos_serial", "", 1), c.params, c.state, steps);
  ASSERT_TRUE(all_finite(ref)) << what << ": aos_serial";
  int compared = 0;
  std::set<std::string> ran{"aos_serial"};
  test::each_runnable_at_one_and_two_threads(ran, [&](const test::Runnable& r, int threads) {
    const VariantInfo& v = r.v->info;
    for (int capacity : {0, 8}) {
      const SolverChoice choice =
          resolve_choice(std::string(v.name), v.tunable ? "dynamic,1" : "", threads, r.isa);
      const ParticleSet got = run_steps(choice, c.params, c.state, steps, capacity);
      EXPECT_TRUE(all_finite(got)) << what << ": " << choice.label();
      const StateDifference d = compare_states(ref, got, c.params.l0);
      EXPECT_TRUE(within(d, CheckTolerances::for_steps(steps, v.precision)))
          << what << ": " << choice.label() << " capacity " << capacity << ": pos " << d.position_l0
          << " vel " << d.velocity << " prs " << d.pressure << " ghosts equal " << d.ghosts_equal;
      ++compared;
    }
  });
  EXPECT_GE(compared, 2) << what;
  test::skip_unless_compared(ran, what);
}

// Semi-implicit Euler from rest: v_n = n g dt, z_n = z_0 + g dt^2 n (n + 1) / 2.
TEST(Extremes, SingleParticleFallsAsSemiImplicitEuler) {
  Case c{box_params(), {}};
  const double z0 = 9 * c.params.l0;
  add(c.state, kFluid, 5 * c.params.l0, 5 * c.params.l0, z0);
  const long steps = 200;  // 0.1 s: it falls 4.9 cm of the 18 cm available
  for (const test::Runnable& r : test::runnable_variants()) {
    const VariantEntry& v = *r.v;
    const ParticleSet s =
        run_steps(resolve_choice(std::string(v.info.name), "", 1, r.isa), c.params, c.state, steps);
    const double g = c.params.gravity[2], dt = c.params.dt;
    const double w = steps * g * dt, z = z0 + g * dt * dt * steps * (steps + 1) / 2.0;
    const double tol = 1e-13 * precision_scale(v.info.precision);
    EXPECT_NEAR(s.vel[2], w, tol * std::abs(w)) << r.name();
    EXPECT_NEAR(s.pos[2], z, tol * z0) << r.name();
    EXPECT_EQ(s.vel[0], 0.0);
    // Untouched: x stays as stored (fp32 stores it in float).
    const double x0 = 5 * c.params.l0;
    EXPECT_EQ(s.pos[0],
              v.info.precision == "fp32" ? static_cast<double>(static_cast<float>(x0)) : x0);
    EXPECT_EQ(s.prs[0], 0.0);
  }
}

TEST(Extremes, OneParticleAndNoFluidScenes) {
  Case one_wall{box_params(), {}};
  add(one_wall.state, kWall, 0.1, 0.1, 0.1);
  expect_all_variants_agree(one_wall, 5, "a single wall particle");
  Case walls{box_params(), {}};  // a 3-layer floor, no fluid: nothing moves, pressure computed
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 3; ++k)
        add(walls.state, kWall, (i + 0.5) * 0.02, (j + 0.5) * 0.02, (k + 0.5) * 0.02);
  expect_all_variants_agree(walls, 5, "walls without fluid");
}

// 100 fluid particles at random in a 2 l0 cube inside one corner bucket (whose nominal load
// is ~12), at least 0.3 l0 apart, over a wall floor: they blow apart, identically in every
// variant.
TEST(Extremes, CrowdedBucketInACorner) {
  Case c{box_params(), {}};
  const double l0 = c.params.l0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) add(c.state, kWall, (i + 0.5) * l0, (j + 0.5) * l0, 0.5 * l0);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 2.0 * l0);
  const double z0 = c.params.bucket_edge + 0.05 * l0;  // the second layer of buckets
  while (c.state.count(kFluid) < 100) {
    const double x = 0.05 * l0 + u(rng), y = 0.05 * l0 + u(rng), z = z0 + u(rng);
    bool apart = true;
    for (std::size_t j = 0; j < c.state.size() && apart; ++j)
      apart = std::hypot(c.state.pos[3 * j] - x, c.state.pos[3 * j + 1] - y,
                         c.state.pos[3 * j + 2] - z) > 0.3 * l0;
    if (apart) add(c.state, kFluid, x, y, z);
  }
  const Params& p = c.params;
  EXPECT_EQ(bucket_of(p, 0.06 * l0, 0.06 * l0, z0),
            bucket_of(p, 2.04 * l0, 2.04 * l0, z0 + 1.99 * l0));
  expect_all_variants_agree(c, 2, "100 particles crowded in one bucket");
}

// Particles exactly on bucket faces and on every face of the domain box (inside: the test is
// min <= x <= max), and particles leaving through each of the six faces within a step.
TEST(Extremes, BoundariesAndLeavingThroughEveryFace) {
  Case c{box_params(), {}};
  const Params& p = c.params;
  const double e = p.bucket_edge, top = p.domain_max[0];
  // A compressed 5 x 5 x 5 lattice block (0.8 l0) centred on a bucket corner, stirred: 25 of
  // its particles lie exactly on each of the three bucket faces there, and all interact.
  const double h = 0.8 * p.l0;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int k = -2; k <= 2; ++k)
        add(c.state, kFluid, 2 * e + i * h, 2 * e + j * h, 2 * e + k * h, 0.1 * std::sin(i + 2 * j),
            0.1 * std::cos(3 * k - j), 0.05 * std::sin(i * k));
  add(c.state, kFluid, 0.0, 0.5 * top, 0.5 * top);  // on the domain faces
  add(c.state, kFluid, top, 0.5 * top, 0.6 * top);
  add(c.state, kWall, 0.5 * top, 0.0, 0.5 * top);
  add(c.state, kWall, 0.5 * top, top, 0.5 * top);
  add(c.state, kFluid, 0.3 * top, 0.3 * top, 0.0);
  add(c.state, kFluid, 0.7 * top, 0.7 * top, top);
  const double speed = 10.0;  // m/s: 5 mm a step, below the sound speed
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-1, 1}) {
      double x[3] = {0.5 * top, 0.45 * top, 0.55 * top}, v[3] = {0, 0, 0};
      x[axis] = side < 0 ? 0.1 * p.l0 : top - 0.1 * p.l0;
      v[axis] = side * speed;
      add(c.state, kFluid, x[0], x[1], x[2], v[0], v[1], v[2]);
    }
  const std::size_t ghosts0 = c.state.count(kGhost);
  expect_all_variants_agree(c, 3, "boundaries and leaving particles");
  const ParticleSet ref = run_steps(resolve_choice("aos_serial", "", 1), p, c.state, 3);
  EXPECT_GE(ref.count(kGhost), ghosts0 + 6);  // all six leavers are out
}

// The guard stops a blow-up within a few steps with the step and a reason: an absurd time
// step, an absurd sound speed, a particle given a huge velocity.
TEST(Extremes, GuardCatchesBlowUpsEarly) {
  struct Blow {
    const char* what;
    double dt_factor, sound_speed, kick;
    const char* reason;
  };
  for (const Blow& b :
       {Blow{"100x dt", 100, 22, 0, "left the domain"}, Blow{"100x sound speed", 1, 2200, 0, ""},
        Blow{"a particle at 1000 m/s", 1, 22, 1000, "exceeds the sound speed"}}) {
    SCOPED_TRACE(b.what);
    Scene scene = test::reference_scene("hydrostatic");
    scene.dt *= b.dt_factor;
    scene.physics.sound_speed = b.sound_speed;
    const Params params = make_params(scene);
    for (const test::Runnable& runnable : test::runnable_variants()) {
      const VariantEntry& v = *runnable.v;
      auto solver = v.make(params, runnable.options());
      ParticleSet s = generate_particles(scene);
      for (std::size_t i = 0; i < s.size() && b.kick > 0; ++i)
        if (s.type[i] == kFluid) {
          s.vel[3 * i] = b.kick;
          break;
        }
      solver->load(s);
      RunSettings cfg;
      cfg.steps = 100;
      cfg.output_dir = testing::TempDir() + "/mps_guard_" + runnable.name();
      const RunResult r = run_simulation(*solver, params, cfg);
      ASSERT_TRUE(r.instability.has_value()) << runnable.name();
      EXPECT_LE(r.unstable_step, 20) << runnable.name() << ": " << r.instability->reason;
      EXPECT_NE(r.instability->reason.find(b.reason), std::string::npos) << r.instability->reason;
      std::filesystem::remove_all(cfg.output_dir);
    }
  }
}

TEST(ModelOnlyWhatIsNeeded, SwitchedOffTermsAreNotRun) {
  Scene scene = test::reference_scene("hydrostatic");
  scene.physics.viscosity_term = false;
  scene.physics.collision_term = false;
  const Params params = make_params(scene);
  const std::vector<Kernel> kernels = step_kernels(params);
  EXPECT_EQ(std::count(kernels.begin(), kernels.end(), Kernel::viscosity), 0);
  EXPECT_EQ(std::count(kernels.begin(), kernels.end(), Kernel::collision), 0);
  auto solver = find_variant("aos_serial")->make(params, {});
  solver->load(generate_particles(scene));
  RunSettings cfg;
  cfg.steps = 10;
  const RunResult r = run_simulation(*solver, params, cfg);
  EXPECT_EQ(r.kernels.calls[index(Kernel::viscosity)], 0);
  EXPECT_EQ(r.kernels.calls[index(Kernel::collision)], 0);
  EXPECT_EQ(r.kernels.calls[index(Kernel::pressure)], 10);
  // Without them the run differs from the full model, but only a little over 10 steps.
  Scene full = test::reference_scene("hydrostatic");
  const Params pf = make_params(full);
  const ParticleSet with =
      run_steps(resolve_choice("aos_serial", "", 1), pf, generate_particles(full), 10);
  const StateDifference d = compare_states(with, solver->canonical(), pf.l0);
  EXPECT_GT(d.velocity, 0.0);
  EXPECT_LT(d.position_l0, 1e-2);
}

TEST(ModelOnlyWhatIsNeeded, EveryVariantAgreesWithTermsOff) {
  Scene scene = test::reference_scene("hydrostatic");
  scene.physics.viscosity_term = false;
  const Params params = make_params(scene);
  expect_all_variants_agree({params, generate_particles(scene)}, 10, "viscosity off");
  scene.physics.viscosity_term = true;
  scene.physics.collision_term = false;
  const Params p2 = make_params(scene);
  expect_all_variants_agree({p2, generate_particles(scene)}, 10, "collision off");
}

// Skipping dry walls changes nothing: a wall with no fluid within re has pressure exactly 0
// either way, so every variant's state is bitwise the same with and without the skip, after
// steps in which the surge wets new walls; and the skip does skip most walls.
TEST(ModelOnlyWhatIsNeeded, SkippingDryWallsChangesNothing) {
  Scene scene = test::reference_scene("textbook_19136");
  const Params full = make_params(scene);
  scene.physics.skip_dry_walls = true;
  const Params skip = make_params(scene);
  const ParticleSet initial = generate_particles(scene);
  const long steps = 30;
  const auto work_full = count_work(initial, full), work_skip = count_work(initial, skip);
  const double computed = work_skip[index(Kernel::pressure)].particles,
               all = work_full[index(Kernel::pressure)].particles;
  EXPECT_LT(computed, 0.5 * all);                       // most walls are dry at the start
  EXPECT_GT(computed, initial.count(kFluid) + 1000.0);  // walls touching the water are not
  int compared = 0;
  for (const test::Runnable& r : test::runnable_variants()) {
    const VariantEntry& v = *r.v;
    const SolverChoice choice =
        resolve_choice(std::string(v.info.name), "", v.info.tunable ? 2 : 1, r.isa);
    const ParticleSet a = run_steps(choice, full, initial, steps),
                      b = run_steps(choice, skip, initial, steps);
    EXPECT_EQ(checksum(a), checksum(b)) << choice.label();
    const StateDifference d = compare_states(a, b, full.l0);
    EXPECT_EQ(d.position_l0, 0.0) << choice.label();
    EXPECT_EQ(d.pressure, 0.0) << choice.label();
    ++compared;
  }
  EXPECT_GE(compared, 2);
}

}  // namespace
}  // namespace mps
