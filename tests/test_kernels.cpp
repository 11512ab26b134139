// Kernels of every registered variant against brute force, and analytic cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "harness/check.hpp"
#include "harness/kernel_check.hpp"
#include "kernels/reference.hpp"
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"
#include "variants/common/hwy_targets.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

class KernelsAgainstBruteForce : public ::testing::TestWithParam<std::string> {};

// The parameter names a variant, or a Highway variant at one target (nlist_hwy@AVX2): its
// solver options, or a skip when this CPU cannot run it.
struct Param {
  const VariantEntry* v;
  SolverOptions options;
};
Param param_of(const std::string& name) {
  const auto at = name.find('@');
  const VariantEntry* v = find_variant(name.substr(0, at));
  SolverOptions o;
  if (at != std::string::npos) o.isa = name.substr(at + 1);
  return {v, o};
}
#define MPS_SKIP_UNLESS_RUNNABLE(p)                                                     \
  do {                                                                                  \
    if (!(p).v->availability().available) GTEST_SKIP() << (p).v->availability().reason; \
    if (!(p).options.isa.empty()) {                                                     \
      const auto runs = (p).v->targets();                                               \
      if (std::find(runs.begin(), runs.end(), (p).options.isa) == runs.end())           \
        GTEST_SKIP() << "this CPU does not run the Highway target " << (p).options.isa; \
    }                                                                                   \
  } while (0)

TEST_P(KernelsAgainstBruteForce, EveryKernelOnEveryCloud) {
  const Param prm = param_of(GetParam());
  const VariantEntry* v = prm.v;
  ASSERT_NE(v, nullptr);
  MPS_SKIP_UNLESS_RUNNABLE(prm);
  for (auto spec :
       {reference::CloudSpec{.jitter = 0.0}, reference::CloudSpec{.jitter = 0.35, .seed = 7},
        reference::CloudSpec{.random = true, .seed = 11},
        reference::CloudSpec{
            .nx = 5, .ny = 17, .nz = 6, .jitter = 0.2, .speed = 2.0, .seed = 21}}) {
    reference::Cloud cloud = reference::make_cloud(spec);
    std::vector<KernelDifference> diffs = compare_with_reference(*v, cloud, prm.options);
    if (!spec.random)  // random clouds put pairs 0.3 l0 apart: they explode in one step
      for (const KernelDifference& k : compare_steps_with_reference(*v, cloud, 3, prm.options))
        diffs.push_back(k);
    for (const KernelDifference& k : diffs) {
      EXPECT_LT(k.max_relative, kernel_tolerance(v->info.precision))
          << name(k.kernel) << " step " << k.step << " (" << k.field << ")";
      EXPECT_TRUE(k.types_equal) << name(k.kernel) << " step " << k.step;
    }
    // The clouds exercise ghosting in both updates.
    std::size_t ghosts0 = cloud.state.count(kGhost);
    EXPECT_GT(cloud.state.size(), 0u);
    for (Kernel k : {Kernel::update1, Kernel::update2}) {
      auto solver = v->make(cloud.params, prm.options);
      solver->load(cloud.state);
      solver->run(Kernel::bucket);
      solver->run(Kernel::relocate);
      solver->run(k);
      EXPECT_GT(solver->canonical().count(kGhost), ghosts0) << name(k);
    }
  }
}

// Coincident particles (r = 0: two fluid, and a fluid on a wall particle) and a pair 1e-13 l0
// apart: the separation floor (kernels/pair_interactions.hpp) keeps every kernel finite, and
// every variant follows the brute force there as well.
reference::Cloud coincident_cloud() {
  reference::Cloud c = reference::make_cloud({.jitter = 0.2, .seed = 5});
  std::vector<int> fluid, wall;
  for (int i = 0; i < static_cast<int>(c.state.size()); ++i)
    (c.state.type[i] == kFluid ? fluid : wall).push_back(i);
  auto put = [&](int moved, int onto, double dx) {
    for (int k = 0; k < 3; ++k) c.state.pos[3 * moved + k] = c.state.pos[3 * onto + k];
    c.state.pos[3 * moved] += dx;
  };
  const int mid = static_cast<int>(fluid.size()) / 2;
  put(fluid[mid + 1], fluid[mid], 0.0);
  put(fluid[mid + 5], fluid[mid + 4], 1e-13 * c.params.l0);
  put(fluid[1], wall[wall.size() - 1], 0.0);
  return c;
}

TEST_P(KernelsAgainstBruteForce, CoincidentParticlesStayFinite) {
  const Param prm = param_of(GetParam());
  const VariantEntry* v = prm.v;
  MPS_SKIP_UNLESS_RUNNABLE(prm);
  const reference::Cloud cloud = coincident_cloud();
  for (const KernelDifference& k : compare_with_reference(*v, cloud, prm.options))
    EXPECT_LT(k.max_relative, kernel_tolerance(v->info.precision))
        << name(k.kernel) << " (" << k.field << ")";
  auto solver = v->make(cloud.params, prm.options);
  solver->load(cloud.state);
  for (Kernel k : kStepKernels) solver->run(k);
  const ParticleSet& s = solver->canonical();
  for (const std::vector<double>* field : {&s.pos, &s.vel, &s.prs})
    for (double x : *field) ASSERT_TRUE(std::isfinite(x));
  EXPECT_GT(*std::max_element(s.prs.begin(), s.prs.end()), 0.0);
}

// Every variant, and every Highway variant once per target compiled in (the same test names on
// every CPU; those it cannot run are skipped with the reason).
std::vector<std::string> variant_names() {
  std::vector<std::string> names;
  for (const auto& v : variants()) {
    if (!v.targets) {
      names.emplace_back(v.info.name);
      continue;
    }
    for (const HwyTarget& t : compiled_hwy_targets())
      names.push_back(std::string(v.info.name) + "@" + t.name);
  }
  return names;
}
INSTANTIATE_TEST_SUITE_P(AllVariants, KernelsAgainstBruteForce,
                         ::testing::ValuesIn(variant_names()), [](const auto& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '@', '_');
                           return n;
                         });

TEST(KernelCheck, DetectsAWrongRadius) {
  // The comparison must be able to fail: a variant given a 5 % smaller radius differs.
  reference::Cloud cloud = reference::make_cloud({.jitter = 0.3, .seed = 2});
  AosState s;
  s.params = cloud.params;
  s.params.re *= 0.95;
  s.params.re2 = s.params.re * s.params.re;
  s.load(cloud.state);
  aos::build_buckets(s);
  aos_serial::pressure(s);
  ParticleSet want = cloud.state;
  reference::pressure(want, cloud.params);
  double diff = 0;
  for (std::size_t i = 0; i < want.size(); ++i)
    diff = std::max(diff, std::abs(want.prs[i] - s.p.prs[i]));
  EXPECT_GT(diff, 1e3);
}

// Two fluid particles approaching head-on at +-v bounce apart at -+e v (restitution).
TEST(Analytic, HeadOnCollisionRestitution) {
  reference::Cloud cloud = reference::make_cloud({.nx = 1, .ny = 1, .nz = 1, .wall_layers = 0});
  ParticleSet& p = cloud.state;
  p.resize(2);
  const double v = 0.7, gap = 0.5 * 0.02;
  p.type = {kFluid, kFluid};
  p.pos = {0.01, 0.01, 0.01, 0.01 + gap, 0.01, 0.01};
  p.vel = {v, 0, 0, -v, 0, 0};
  AosState s;
  s.params = cloud.params;
  s.load(p);
  aos::build_buckets(s);
  aos_serial::collision(s);
  const double e = cloud.params.restitution;
  EXPECT_NEAR(s.p.vel[0], -e * v, 1e-14);
  EXPECT_NEAR(s.p.vel[3], e * v, 1e-14);
  // Separating pairs are left alone.
  p.vel = {-v, 0, 0, v, 0, 0};
  s.load(p);
  aos::build_buckets(s);
  aos_serial::collision(s);
  EXPECT_EQ(s.p.vel[0], -v);
  EXPECT_EQ(s.p.vel[3], v);
}

// A uniform velocity field has no viscous acceleration: a = 0 exactly, and update1 adds
// only gravity: w = g dt.
TEST(Analytic, UniformFlowFeelsOnlyGravity) {
  reference::Cloud cloud = reference::make_cloud({.jitter = 0.3, .seed = 4});
  ParticleSet p = cloud.state;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] == kWall) p.type[i] = kFluid;  // walls would be at rest: no uniform flow
    p.vel[3 * i] = p.type[i] == kFluid ? 0.3 : 0.0;
    p.vel[3 * i + 1] = p.vel[3 * i + 2] = 0.0;
  }
  AosState s;
  s.params = cloud.params;
  s.load(p);
  aos::build_buckets(s);
  aos_serial::viscosity(s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.type[i] != kFluid) continue;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(s.p.acc[3 * i + k], 0.0);
  }
  aos_serial::update1(s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (s.p.type[i] != kFluid) continue;
    EXPECT_EQ(s.p.vel[3 * i], 0.3);
    EXPECT_EQ(s.p.vel[3 * i + 2], -9.8 * cloud.params.dt);
  }
}

// On a perfect lattice interior particles have n = n0, so P = 0; a uniform pressure
// pushes nothing (P_j - Pmin = 0).
TEST(Analytic, LatticeIsPressureFreeAndUniformPressureExertsNoForce) {
  reference::Cloud cloud = reference::make_cloud({.nx = 9, .ny = 9, .nz = 9, .wall_layers = 0});
  AosState s;
  s.params = cloud.params;
  ParticleSet p = cloud.state;
  for (auto& t : p.type) t = kFluid;
  s.load(p);
  aos::build_buckets(s);
  aos_serial::pressure(s);
  const int centre = 4 * 81 + 4 * 9 + 4;
  EXPECT_LT(std::abs(s.p.prs[centre]), 1e-6);  // round-off of rho c^2 (n - n0)
  for (auto& pr : s.p.prs) pr = 1234.5;
  aos_serial::pressure_gradient(s);
  for (std::size_t i = 0; i < p.size(); ++i) EXPECT_EQ(s.p.acc[3 * i + 2], 0.0);
}

// Updates: u += a dt then x += u dt (update1); u += a dt, x += a dt^2 (update2); walls fixed.
TEST(Analytic, UpdatesAndGhosting) {
  reference::Cloud cloud = reference::make_cloud({.nx = 2, .ny = 1, .nz = 1, .wall_layers = 0});
  const double dt = cloud.params.dt;
  ParticleSet p;
  p.resize(3);
  p.type = {kFluid, kWall, kFluid};
  p.pos = {0.01, 0.01, 0.01, 0.02, 0.01, 0.01, 0.01, 0.01, cloud.params.domain_max[2] - 1e-4};
  p.vel = {1.0, 2.0, 3.0, 0, 0, 0, 0, 0, 1.0};
  p.acc = {10.0, 0, -10.0, 5, 5, 5, 0, 0, 0};
  AosState s;
  s.params = cloud.params;
  s.load(p);
  aos_serial::update1(s);
  EXPECT_DOUBLE_EQ(s.p.vel[0], 1.0 + 10.0 * dt);
  EXPECT_DOUBLE_EQ(s.p.pos[0], 0.01 + (1.0 + 10.0 * dt) * dt);
  EXPECT_DOUBLE_EQ(s.p.pos[2], 0.01 + (3.0 + (-10.0 + cloud.params.gravity[2]) * dt) * dt);  // + g
  EXPECT_EQ(s.p.acc[0], 0.0);
  EXPECT_EQ(s.p.pos[3], 0.02);     // the wall did not move
  EXPECT_EQ(s.p.acc[3], 5.0);      // nor was it touched
  EXPECT_EQ(s.p.type[2], kGhost);  // left through the top: a ghost at rest
  EXPECT_EQ(s.p.vel[8], 0.0);
  s.p.acc[0] = 4.0;
  const double x0 = s.p.pos[0], u0 = s.p.vel[0];
  aos_serial::update2(s);
  EXPECT_DOUBLE_EQ(s.p.vel[0], u0 + 4.0 * dt);
  EXPECT_DOUBLE_EQ(s.p.pos[0], x0 + 4.0 * dt * dt);
  EXPECT_EQ(s.p.pos[3], 0.02);  // the wall still has not moved
  EXPECT_EQ(s.p.vel[3], 0.0);
}

// Cutoffs are strict (r^2 < radius^2): a pair exactly at the radius is not a neighbour.
struct PairAtRadius {
  AosState s;
  double dist2;
};
PairAtRadius two_fluid_particles(double separation) {
  reference::Cloud cloud = reference::make_cloud({.nx = 4, .ny = 4, .nz = 4, .wall_layers = 0});
  PairAtRadius out;
  ParticleSet p;
  p.resize(3);
  p.type = {kFluid, kFluid, kGhost};
  p.pos = {0.02, 0.02, 0.02, 0.02 + separation, 0.02, 0.02, 0.0, 0.0, 0.0};
  const double d = p.pos[3] - p.pos[0];
  out.dist2 = d * d;  // exactly what the kernels compute
  out.s.params = cloud.params;
  out.s.load(p);
  return out;
}

TEST(Cutoff, CollisionIsStrictAtRlim) {
  for (bool just_inside : {false, true}) {
    PairAtRadius c = two_fluid_particles(0.018);
    c.s.params.rlim2 = just_inside ? std::nextafter(c.dist2, 1.0) : c.dist2;
    c.s.p.vel = {0.5, 0, 0, -0.5, 0, 0, 0, 0, 0};
    aos::build_buckets(c.s);
    aos_serial::collision(c.s);
    if (just_inside)
      EXPECT_LT(c.s.p.vel[0], 0.0);  // bounced
    else
      EXPECT_EQ(c.s.p.vel[0], 0.5);  // untouched: the pair sits exactly on rlim
  }
}

TEST(Cutoff, MinimumPressureIsStrictAtRe) {
  // i and j exactly re apart (w = 0 there, so only the minimum can tell), k one l0 above i.
  for (bool just_inside : {false, true}) {
    PairAtRadius c = two_fluid_particles(0.042);
    ParticleSet& p = c.s.p;
    p.type[2] = kFluid;
    p.pos[6] = p.pos[0], p.pos[7] = p.pos[1], p.pos[8] = p.pos[2] + 0.02;
    c.s.params.re2 = just_inside ? std::nextafter(c.dist2, 1.0) : c.dist2;
    c.s.params.re = std::sqrt(c.s.params.re2);
    p.prs = {500.0, 100.0, 1000.0};
    aos::build_buckets(c.s);
    aos_serial::pressure_gradient(c.s);
    const Params& q = c.s.params;
    const double pmin = just_inside ? 100.0 : 500.0;
    const double r = 0.02, w = q.re / r - 1.0;
    // a_z = (A3 / rho) (P_k - Pmin) dz w / r^2 (j contributes w = 0 when inside)
    const double want = q.A3 / q.density * (1000.0 - pmin) * 0.02 * w / (r * r);
    EXPECT_NEAR(p.acc[2], want, 1e-9 * std::abs(want)) << just_inside;
  }
}

}  // namespace
}  // namespace mps
