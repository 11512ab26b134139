// nlist_avx512's neighbour list: complete whenever the bucket walk would find a pair in range,
// including steps in which particles move further than half the skin (update1 re-lists them;
// after update2, only the lists that can miss a pair) and with particles leaving the domain.
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "harness/check.hpp"
#include "harness/kernel_check.hpp"
#include "kernels/pair_interactions.hpp"
#include "kernels/params.hpp"
#include "kernels/reference.hpp"
#include "kernels/scene.hpp"
#include "tests/test_helpers.hpp"
#include "variants/common/hwy_targets.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/state.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"
#include "variants/nlist_hwy/list_build.hpp"
#include "variants/nlist_hwy_mixed/kernels.hpp"
#include "variants/registry.hpp"

namespace mps {
namespace {

// Most tests here call nlist_avx512's kernels themselves: x86-64 code, built only there; the
// Highway ones run everywhere.
#if defined(__x86_64__) && MPS_AVX512_VARIANTS_BUILT
// Whether sorted particle k's padded list holds sorted particle j.
bool padded_list_holds(const NlistState& s, int k, int j) {
  const int g = k / 8, lane = k % 8;
  for (int t = 0; t < s.ell_length[g]; ++t)
    if (s.ell[s.ell_offset[g] + 8 * t + lane] == j) return true;
  return false;
}

double counter(const Solver& s, const std::string& name) {
  for (const auto& [k, v] : s.counters())
    if (k == name) return v;
  return -1;
}

TEST(NeighbourList, FastParticlesStayExactAndAreListedWhereTheyMoved) {
  const VariantEntry* v = find_variant("nlist_avx512");
  ASSERT_NE(v, nullptr);
  if (!v->availability().available) GTEST_SKIP() << v->availability().reason;
  // Up to 6.9 m/s with dt = 0.5 ms: up to 3.5 mm a step, far beyond the skin (0.02 re = 0.8
  // mm), within the bucket margin (4.2 mm) that the bucket walk itself relies on: update1
  // re-sorts and re-lists them where they are.
  const reference::Cloud cloud = reference::make_cloud({.jitter = 0.2, .speed = 4.0, .seed = 3});
  for (const KernelDifference& k : compare_steps_with_reference(*v, cloud, 2)) {
    EXPECT_LT(k.max_relative, kernel_tolerance("fp64"))
        << name(k.kernel) << " step " << k.step << " (" << k.field << ")";
    EXPECT_TRUE(k.types_equal) << name(k.kernel) << " step " << k.step;
  }
  auto solver = v->make(cloud.params, {});
  solver->load(cloud.state);
  for (int step = 0; step < 2; ++step)
    for (Kernel k : step_kernels(cloud.params)) solver->run(k);
  // One full build at the first step's start and one in each update1; any others are full
  // rebuilds after update2 (its a dt^2 reached the skin here: the cloud's pressures are random).
  const double full_rebuilds = counter(*solver, "neighbour_list_rebuilds_mid_step") -
                               counter(*solver, "neighbour_list_partial_rebuilds");
  EXPECT_EQ(counter(*solver, "neighbour_list_builds") - full_rebuilds, 3);
  EXPECT_GT(counter(*solver, "neighbour_list_entries_per_particle"), 10);
}

// Moves sorted particle k by d along x in update2 (x += a dt^2), nothing else moving.
void move_in_update2(NlistState& s, const std::vector<std::pair<int, double>>& moves) {
  const double dt = s.params.dt;
  for (std::size_t k = 0; k < s.size(); ++k) s.ax[k] = s.ay[k] = s.az[k] = 0.0;
  for (auto [k, d] : moves) s.ax[k] = d / (dt * dt);
  nlist_avx512::update2(s);
}

// The invariant behind the rule: after the particles moved, every pair inside re is in the
// list. Two particles approach head-on from just beyond the list radius (re + skin) and end
// inside re after update2; ensure_list must rebuild before the next neighbour kernel.
TEST(NeighbourList, EveryPairInsideReIsListedAfterTheParticlesMove) {
  if (!find_variant("nlist_avx512")->availability().available) GTEST_SKIP() << "no AVX-512";
  const double l0 = 0.02, dt = 5e-4;
  const Params params = make_params(Physics{}, l0, dt, {0.0, 0.0, 0.0}, {0.4, 0.4, 0.4});
  NlistState s(params, {});
  const double step = 0.6 * s.skin, gap = params.re + s.skin + 0.01 * s.skin;
  ASSERT_LT(gap - 2 * step, params.re);
  ParticleSet two;
  two.resize(2);
  for (int i = 0; i < 2; ++i) {
    two.type[i] = kFluid;
    two.pos[3 * i] = 0.1 + i * gap, two.pos[3 * i + 1] = two.pos[3 * i + 2] = 0.2;
  }
  s.load(two);
  nlist_avx512::bucket(s);
  nlist_avx512::relocate(s);
  auto listed = [&](int k, int j) { return padded_list_holds(s, k, j); };
  // A step's update1 sorts and lists them (nothing moves: no velocity, no gravity).
  s.params.gravity = {0.0, 0.0, 0.0};
  nlist_avx512::update1(s);
  EXPECT_FALSE(listed(0, 1));  // beyond re + skin at the build
  move_in_update2(s, {{0, step}, {1, -step}});
  const double r = std::abs(s.x[1] - s.x[0]);
  ASSERT_LT(r, params.re);  // now inside re
  // The next step: its bucket build and relocate must leave the list complete.
  nlist_avx512::bucket(s);
  nlist_avx512::relocate(s);
  EXPECT_TRUE(listed(0, 1) && listed(1, 0)) << "pair at " << r / l0 << " l0 missing from the list";
  EXPECT_EQ(s.list_rebuilds, 1);
}

// Partial rebuilds: a particle that moved a medium distance (less than skin / 2) and one that
// moved a large one (more than skin / 2, less than skin) approach head-on from just beyond the
// list radius and end inside re. The rule must rebuild both lists (d_medium + max d > skin),
// not only the fast particle's, and leave a resting particle far away alone.
TEST(NeighbourList, PartialRebuildRelistsEveryListThatCanMissAPair) {
  if (!find_variant("nlist_avx512")->availability().available) GTEST_SKIP() << "no AVX-512";
  const double l0 = 0.02, dt = 5e-4;
  const Params params = make_params(Physics{}, l0, dt, {0.0, 0.0, 0.0}, {0.4, 0.4, 0.4});
  NlistState s(params, {});
  const double medium = 0.4 * s.skin, fast = 0.7 * s.skin;
  const double gap = params.re + s.skin + 0.01 * s.skin;
  ASSERT_LT(gap - medium - fast, params.re);
  ParticleSet three;
  three.resize(3);
  const double x[3] = {0.1, 0.1 + gap, 0.3};
  for (int i = 0; i < 3; ++i) {
    three.type[i] = kFluid;
    three.pos[3 * i] = x[i], three.pos[3 * i + 1] = three.pos[3 * i + 2] = 0.2;
  }
  s.load(three);
  nlist_avx512::bucket(s);
  nlist_avx512::relocate(s);
  const auto listed = [&](int i, int j) {
    const int k = s.where[i], m = s.where[j];
    return padded_list_holds(s, k, m);
  };
  s.params.gravity = {0.0, 0.0, 0.0};
  nlist_avx512::update1(s);
  EXPECT_FALSE(listed(0, 1));
  move_in_update2(s, {{s.where[0], medium}, {s.where[1], -fast}});
  ASSERT_LT(std::abs(s.x[s.where[1]] - s.x[s.where[0]]), params.re);
  nlist_avx512::bucket(s);
  nlist_avx512::relocate(s);
  EXPECT_TRUE(listed(0, 1)) << "the medium particle's list misses the fast one";
  EXPECT_TRUE(listed(1, 0)) << "the fast particle's list misses the medium one";
  EXPECT_EQ(s.list_partial_rebuilds, 1);
  EXPECT_EQ(s.particles_relisted, 2);  // not the resting particle
}

#endif  // __x86_64__ && MPS_AVX512_VARIANTS_BUILT

// The affinity schedule gives every group to exactly one thread in each kernel (its share's
// front, or a thief at the back): the same bits as the runtime's schedule at any thread count,
// including 3 threads (two victims to steal from) and more threads than cores. A chunk skipped
// leaves stale accelerations; one walked twice adds its fluid-wall pairs to the walls twice.
TEST(NeighbourList, AffinityScheduleGivesTheSameBitsForAnyThreadCount) {
  const Scene scene = test::reference_scene("textbook_19136");
  const Params params = make_params(scene);
  const ParticleSet initial = generate_particles(scene);
  const long steps = 12;
  for (const char* variant :
       {"nlist_hwy", "nlist_hwy_mixed", "nlist_avx512", "nlist_avx512_mixed"}) {
    if (const Availability a = test::availability_of(variant); !a.available)
      GTEST_SKIP() << variant << " and what follows: " << a.reason;
    const ParticleSet reference =
        run_steps(resolve_choice(variant, "dynamic,64", 1), params, initial, steps);
    for (int threads : {1, 2, 3, 4}) {
      const SolverChoice c = resolve_choice(variant, "affinity", threads);
      EXPECT_EQ(checksum(run_steps(c, params, initial, steps)), checksum(reference)) << c.label();
    }
  }
  omp_set_num_threads(1);
}

#if defined(__x86_64__) && MPS_AVX512_VARIANTS_BUILT
// The walls' number densities, against brute force over the cloud (long double). Walls never
// move: their wall-wall part is summed once and no wall lists a wall. In nlist_avx512 walls
// have no lists at all: every fluid-wall pair inside re is in the fluid's list and the fluid's
// walk adds it to the wall, in fixed point, so the walls' densities are the same bits for any
// thread count and schedule. nlist_avx512_mixed keeps the walls' lists of their fluid.
TEST(NeighbourList, WallDensitiesMatchBruteForceWithOrWithoutWallLists) {
  if (!find_variant("nlist_avx512")->availability().available) GTEST_SKIP() << "no AVX-512";
  const reference::Cloud cloud =
      reference::make_cloud({.wall_layers = 3, .jitter = 0.2, .seed = 5});
  const Params& p = cloud.params;
  const ParticleSet& c = cloud.state;
  const int n = static_cast<int>(c.size());
  // Brute force: each particle's wall-wall part and whole number density, by id.
  std::vector<long double> wall_part(n, 0), density(n, 0);
  std::vector<char> wet(n, 0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (j == i || c.type[i] == kGhost || c.type[j] == kGhost) continue;
      const double dx = c.pos[3 * j] - c.pos[3 * i], dy = c.pos[3 * j + 1] - c.pos[3 * i + 1],
                   dz = c.pos[3 * j + 2] - c.pos[3 * i + 2];
      const double d2 = separation2(dx, dy, dz, p.min_dist2);
      if (d2 >= p.re2) continue;
      const long double w =
          number_density_pair(static_cast<long double>(d2), static_cast<long double>(p.re));
      density[i] += w;
      if (c.type[i] == kWall && c.type[j] == kWall) wall_part[i] += w;
      if (c.type[i] == kWall && c.type[j] == kFluid) wet[i] = 1;
    }
  // Walls' whole densities from nlist_avx512's collision walk (or pressure's own walk), by id.
  const auto densities_from_fluid_walk = [&](int threads, omp_sched_t schedule, bool collision) {
    omp_set_num_threads(threads);
    omp_set_schedule(schedule, 1);
    NlistState s(p, {});
    s.load(c);
    nlist_avx512::bucket(s);
    nlist_avx512::relocate(s);
    if (collision) nlist_avx512::collision(s);
    nlist_avx512::pressure(s);  // takes collision's sums, else walks the fluid itself
    std::vector<double> by_id(n, 0.0);
    for (int k = 0; k < s.walls(); ++k) by_id[s.id[k]] = s.fluid_density[k];
    return std::make_pair(by_id, s.walls());
  };
  const auto [one_thread, walls] = densities_from_fluid_walk(1, omp_sched_static, true);
  ASSERT_GT(walls, 0);
  int wet_walls = 0;
  for (int i = 0; i < n; ++i) {
    if (c.type[i] != kWall) continue;
    wet_walls += wet[i];
    const double expected = static_cast<double>(density[i]);
    EXPECT_NEAR(one_thread[i], expected, 1e-13 * expected)
        << "wall " << i << (wet[i] ? " (wet)" : " (dry)");
  }
  EXPECT_GT(wet_walls, 50);  // the cloud has walls in contact with the fluid
  EXPECT_EQ(densities_from_fluid_walk(2, omp_sched_dynamic, true).first, one_thread);
  EXPECT_EQ(densities_from_fluid_walk(2, omp_sched_static, false).first, one_thread);
  omp_set_num_threads(1);

  for (const bool wall_lists : {false, true}) {
    SCOPED_TRACE(wall_lists ? "walls list their fluid (nlist_avx512_mixed)"
                            : "walls have no lists (nlist_avx512)");
    NlistState s(p, {});
    s.walls_from_fluid_walk = !wall_lists;
    s.load(c);
    nlist_avx512::bucket(s);
    nlist_avx512::relocate(s);
    for (int i = 0; i < n; ++i) {
      if (c.type[i] == kGhost) continue;
      const int k = s.where[i];
      for (int j = 0; j < n; ++j) {
        if (j == i || c.type[j] == kGhost) continue;
        const double dx = c.pos[3 * j] - c.pos[3 * i], dy = c.pos[3 * j + 1] - c.pos[3 * i + 1],
                     dz = c.pos[3 * j + 2] - c.pos[3 * i + 2];
        const bool listed = padded_list_holds(s, k, s.where[j]);
        const bool in_range = separation2(dx, dy, dz, p.min_dist2) < p.re2;
        if (c.type[i] == kWall && (c.type[j] == kWall || !wall_lists)) {
          EXPECT_FALSE(listed) << "wall " << i << " lists " << j;
        } else if (in_range) {
          EXPECT_TRUE(listed) << i << " misses " << j;
        }
      }
      if (c.type[i] != kWall) continue;
      EXPECT_GT(s.wall_density[i], 0.0) << "wall " << i;
      EXPECT_NEAR(s.wall_density[i], static_cast<double>(wall_part[i]),
                  1e-13 * static_cast<double>(wall_part[i]))
          << "wall " << i;
    }
  }
}

// The guard's quick filter over the sorted arrays clears only states the generic guard clears:
// after the sort (walls first) a non-finite or supersonic fluid particle, and a ghost that left
// at a non-finite position, each make it defer to the generic guard, which names the particle.
TEST(NeighbourList, GuardFilterDefersEveryUnstableParticle) {
  if (!find_variant("nlist_avx512")->availability().available) GTEST_SKIP() << "no AVX-512";
  const reference::Cloud cloud = reference::make_cloud({.jitter = 0.2, .seed = 7});
  NlistState s(cloud.params, {});
  s.load(cloud.state);
  nlist_avx512::bucket(s);
  ASSERT_GT(s.walls(), 0);
  ASSERT_TRUE(s.certainly_stable());
  int fluid = -1, ghost = -1;
  for (int k = s.walls(); k < static_cast<int>(s.size()); ++k) {
    if (s.type[k] == kFluid && fluid < 0) fluid = k;
    if (s.type[k] == kGhost && ghost < 0) ghost = k;
  }
  ASSERT_GE(fluid, 0);
  ASSERT_GE(ghost, 0);
  const double c = cloud.params.sound_speed;
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 1.01 * c}) {
    const double keep = s.w[fluid];
    s.w[fluid] = bad;
    EXPECT_FALSE(s.certainly_stable()) << "w = " << bad;
    s.w[fluid] = keep;
    const double x = s.x[fluid];
    s.x[fluid] = bad == 1.01 * c ? x : bad;
    EXPECT_EQ(s.certainly_stable(), bad == 1.01 * c) << "x = " << s.x[fluid];
    s.x[fluid] = x;
  }
  s.left_at[s.id[ghost]][1] = std::nan("");
  EXPECT_FALSE(s.certainly_stable());

  // Through the solver: the particle named is the one made unstable.
  const VariantEntry* v = find_variant("nlist_avx512");
  auto solver = v->make(cloud.params, {});
  solver->load(cloud.state);
  solver->run(Kernel::bucket);
  EXPECT_FALSE(solver->check_stability().has_value());
  ParticleSet broken = solver->canonical();
  for (std::size_t i = 0; i < broken.size(); ++i)
    if (broken.type[i] == kFluid) {
      broken.vel[3 * i] = 2.0 * c;
      solver->load(broken);
      solver->run(Kernel::bucket);
      const auto found = solver->check_stability();
      ASSERT_TRUE(found.has_value());
      EXPECT_EQ(found->particle, static_cast<long>(i));
      break;
    }
}

// 1/r from the refined reciprocal square root, against 1/sqrt in long double over every r^2 a
// kernel can see (the separation floor to beyond the list radius, at several spacings): within
// 4 ulp. One Newton step fewer gives about 1e-8 and fails.
TEST(NeighbourList, InverseDistanceIsWithinFourUlp) {
  if (!find_variant("nlist_avx512")->availability().available) GTEST_SKIP() << "no AVX-512";
  std::vector<double> dist2, inv;
  for (double l0 : {1e-3, 0.01, 0.02, 0.1}) {
    const Params p = make_params(Physics{}, l0, 1e-4, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
    const double lo = p.min_dist2, hi = 1.5 * p.bucket_edge * p.bucket_edge;
    for (int i = 0; i < 40000; ++i) dist2.push_back(lo * std::pow(hi / lo, (i + 0.5) / 40000));
  }
  inv.resize(dist2.size());
  nlist_avx512::inverse_distances(dist2.data(), inv.data(), static_cast<int>(dist2.size()));
  double worst = 0;
  for (std::size_t i = 0; i < dist2.size(); ++i) {
    const long double exact = 1.0L / std::sqrt(static_cast<long double>(dist2[i]));
    worst = std::max(worst, static_cast<double>(std::fabs((inv[i] - exact) / exact)));
  }
  EXPECT_LT(worst, 4 * 0x1p-52) << "largest relative error " << worst;
}

#endif  // __x86_64__ && MPS_AVX512_VARIANTS_BUILT

// Every r^2 a kernel can see (the separation floor to beyond the list radius, at several
// spacings), in float.
std::vector<float> float_distances2() {
  std::vector<float> dist2;
  for (double l0 : {1e-3, 0.01, 0.02, 0.1}) {
    const Params p = make_params(Physics{}, l0, 1e-4, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
    const double lo = p.min_dist2, hi = 1.5 * p.bucket_edge * p.bucket_edge;
    for (int i = 0; i < 40000; ++i)
      dist2.push_back(static_cast<float>(lo * std::pow(hi / lo, (i + 0.5) / 40000)));
  }
  return dist2;
}

// The largest relative error of float 1/r against 1/sqrt in long double.
double worst_float_inverse_error(const std::vector<float>& dist2, const std::vector<float>& inv) {
  double worst = 0;
  for (std::size_t i = 0; i < dist2.size(); ++i) {
    const long double exact = 1.0L / std::sqrt(static_cast<long double>(dist2[i]));
    worst = std::max(worst, static_cast<double>(std::fabs((inv[i] - exact) / exact)));
  }
  return worst;
}

#if defined(__x86_64__) && MPS_AVX512_VARIANTS_BUILT
// The float 1/r of nlist_avx512_mixed (one Newton step): within 4 float ulp. Without the Newton
// step it is about 6e-5 and fails.
TEST(NeighbourList, FloatInverseDistanceIsWithinFourUlp) {
  if (!find_variant("nlist_avx512_mixed")->availability().available) GTEST_SKIP() << "no AVX-512";
  const std::vector<float> dist2 = float_distances2();
  std::vector<float> inv(dist2.size());
  nlist_avx512_mixed::inverse_distances(dist2.data(), inv.data(), static_cast<int>(dist2.size()));
  const double worst = worst_float_inverse_error(dist2, inv);
  EXPECT_LT(worst, 4 * 0x1p-23) << "largest relative error " << worst;
}

#endif  // __x86_64__ && MPS_AVX512_VARIANTS_BUILT

// nlist_hwy_mixed's float 1/r on every Highway target this CPU runs (the estimate and one Newton
// step on AVX-512, a square root and division elsewhere): within 4 float ulp on each.
TEST(NeighbourList, HighwayFloatInverseDistanceIsWithinFourUlpOnEveryTarget) {
  const std::vector<float> dist2 = float_distances2();
  for (const HwyTarget& t : runnable_hwy_targets()) {
    std::vector<float> inv(dist2.size(), 0.0f);
    nlist_hwy_mixed::inverse_distances(hwy_dispatch_index(t.bit), dist2.data(), inv.data(),
                                       static_cast<int>(dist2.size()));
    const double worst = worst_float_inverse_error(dist2, inv);
    EXPECT_LT(worst, 4 * 0x1p-23) << t.name << ": largest relative error " << worst;
  }
}

// Collision's walk sums the fluid's number density for pressure, which takes it only while
// nothing has moved or been re-sorted since: pressure after collision equals pressure without
// it (bitwise: the same sums in the same order), and after update2 or a sort that followed
// collision, pressure equals a second pressure call (which always walks).
TEST(NeighbourList, PressureTakesCollisionsDensityOnlyWhileNothingMoved) {
  for (const char* name : {"nlist_hwy", "nlist_hwy_mixed", "nlist_avx512", "nlist_avx512_mixed"}) {
    SCOPED_TRACE(name);
    if (const Availability a = test::availability_of(name); !a.available)
      GTEST_SKIP() << name << " and what follows: " << a.reason;
    const VariantEntry* v = find_variant(name);
    const reference::Cloud cloud = reference::make_cloud({.jitter = 0.2, .speed = 2.0, .seed = 5});
    auto pressures = [](Solver& s) { return s.canonical().prs; };
    auto run = [](Solver& s, std::initializer_list<Kernel> ks) {
      for (Kernel k : ks) s.run(k);
    };
    auto with = v->make(cloud.params, {}), without = v->make(cloud.params, {});
    with->load(cloud.state), without->load(cloud.state);
    run(*with, {Kernel::bucket, Kernel::relocate, Kernel::viscosity, Kernel::update1,
                Kernel::collision, Kernel::pressure});
    run(*without,
        {Kernel::bucket, Kernel::relocate, Kernel::viscosity, Kernel::update1, Kernel::pressure});
    const std::vector<double> p_with = pressures(*with);
    EXPECT_EQ(p_with, pressures(*without));
    long compressed = 0;
    for (double q : p_with) compressed += q > 0;
    EXPECT_GT(compressed, 50);  // the comparison sees real sums

    // Collision, then the fluid moves: the density it summed is stale.
    run(*with, {Kernel::pressure_gradient, Kernel::collision, Kernel::update2, Kernel::pressure});
    std::vector<double> first = pressures(*with);
    with->run(Kernel::pressure);
    EXPECT_EQ(first, pressures(*with)) << "pressure after update2 used collision's density";
    EXPECT_NE(first, p_with);  // the fluid did move
    // Collision, then a sort: the density is stored by sorted index.
    run(*with, {Kernel::collision, Kernel::bucket, Kernel::relocate, Kernel::pressure});
    first = pressures(*with);
    with->run(Kernel::pressure);
    EXPECT_EQ(first, pressures(*with)) << "pressure after a sort used collision's density";
  }
}

// The list phase through a run's first step, a later step, an output step's partial relist and
// a move after it: each predicate the kernels read follows from the transitions they make.
TEST(NeighbourListPhase, PredicatesFollowTheStepsTransitions) {
  NlistPhase s;
  s.reset();  // load
  EXPECT_FALSE(s.walls_sorted());
  EXPECT_FALSE(s.lists_moved());
  EXPECT_FALSE(s.set_up_by_update1());
  s.sorted();  // the first step's bucket build
  EXPECT_TRUE(s.walls_sorted());
  EXPECT_FALSE(s.walls_prepared());
  EXPECT_TRUE(s.coordinates_fresh());
  s.walls_prepared_now(), s.lists_built();  // its relocate
  EXPECT_TRUE(s.walls_prepared());
  EXPECT_FALSE(s.coordinates_fresh());
  s.moved_by_update1();
  EXPECT_TRUE(s.lists_moved());
  EXPECT_FALSE(s.moves_measured());
  s.sorted(), s.lists_built(), s.listed_by_update1();
  EXPECT_TRUE(s.walls_prepared()) << "a later sort unprepared the walls";
  EXPECT_TRUE(s.set_up_by_update1());
  EXPECT_FALSE(s.lists_moved());
  s.moved_by_update2();
  EXPECT_TRUE(s.lists_moved());
  EXPECT_TRUE(s.moves_measured());
  EXPECT_FALSE(s.coordinates_fresh());
  EXPECT_TRUE(s.set_up_by_update1()) << "update2 took update1's set-up from the next step";
  s.partly_relisted();  // the output step's pressure
  EXPECT_TRUE(s.relisted_since_build());
  EXPECT_FALSE(s.lists_moved());
  s.moved_by_update2();  // moved again before any build: the next check must build every list
  EXPECT_EQ(s.lists(), NlistPhase::Lists::moved_after_relist);
  EXPECT_TRUE(s.relisted_since_build());
  EXPECT_TRUE(s.lists_moved());
  s.lists_built();
  EXPECT_FALSE(s.relisted_since_build());
  s.set_up_taken();  // the next step's relocate
  EXPECT_FALSE(s.set_up_by_update1());
  s.moved_by_update2(), s.lists_checked();
  EXPECT_EQ(s.lists(), NlistPhase::Lists::listed);
  s.reset();
  EXPECT_FALSE(s.walls_sorted());
  EXPECT_EQ(s.lists(), NlistPhase::Lists::unlisted);
}

// Debug builds refuse the transitions no kernel makes.
TEST(NeighbourListPhase, DebugBuildsRefuseTransitionsNoKernelMakes) {
#ifdef NDEBUG
  GTEST_SKIP() << "the transition checks are compiled in debug builds only";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  NlistPhase s;
  s.reset();
  EXPECT_DEATH(s.walls_prepared_now(), "after their sort");
  EXPECT_DEATH(s.lists_checked(), "follows a move");
  EXPECT_DEATH(s.set_up_taken(), "update1 set up");
  s.sorted(), s.lists_built();
  EXPECT_DEATH(s.partly_relisted(), "follows a move");
  s.moved_by_update1();
  EXPECT_DEATH(s.listed_by_update1(), "after its move and sort");
  EXPECT_DEATH(s.moved_by_update2(), "never a move");
#endif
}

// The mixed variants' float pairs: rewritten whenever what a walk reads of them changed.
TEST(NeighbourListPhase, FloatPairsAreRewrittenAfterWhatTheyMirrorChanged) {
  for (bool velocities : {false, true}) {
    SCOPED_TRACE(velocities ? "a walk reading velocities" : "a walk reading positions only");
    EXPECT_TRUE(pairs_to_write(FloatPairs::walls_unwritten, velocities));
    EXPECT_TRUE(pairs_to_write(positions_changed(FloatPairs::walls_unwritten), velocities));
    EXPECT_TRUE(pairs_to_write(velocities_changed(FloatPairs::walls_unwritten), velocities));
    EXPECT_FALSE(pairs_to_write(FloatPairs::current, velocities));
    EXPECT_TRUE(pairs_to_write(positions_changed(FloatPairs::current), velocities));
    EXPECT_EQ(pairs_to_write(velocities_changed(FloatPairs::current), velocities), velocities);
    const FloatPairs moved = positions_changed(FloatPairs::current);
    const FloatPairs collided = velocities_changed(FloatPairs::current);
    EXPECT_TRUE(pairs_to_write(velocities_changed(moved), velocities));
    EXPECT_TRUE(pairs_to_write(positions_changed(collided), velocities));
  }
}

// The thread model's shares (nlist_hwy::affinity_shares, also the affinity schedule's): for any
// thread count, consecutive ranges covering every group once, each within one group's room of an
// equal part, on rooms as uneven as a scene's (walls without lists have none).
TEST(NeighbourList, AffinitySharesSplitTheRoomsEvenlyForAnyThreadCount) {
  std::vector<std::size_t> room_before{0};
  std::size_t largest = 0;
  unsigned seed = 12345;
  for (int g = 0; g < 5000; ++g) {
    seed = seed * 1103515245u + 12345u;
    const std::size_t room = g < 700 ? 0 : 16 + (seed >> 16) % 200;  // walls first, no room
    largest = std::max(largest, room);
    room_before.push_back(room_before.back() + room);
  }
  const double rooms = static_cast<double>(room_before.back());
  for (int threads : {1, 2, 3, 4, 8, 16, 32, 64, 1000}) {
    const std::vector<int> share = nlist_hwy::affinity_shares(room_before, threads);
    ASSERT_EQ(share.size(), static_cast<std::size_t>(threads + 1));
    EXPECT_EQ(share[0], 0);
    EXPECT_EQ(share[threads], 5000);
    for (int q = 0; q < threads; ++q) {
      ASSERT_LE(share[q], share[q + 1]) << threads << " threads, share " << q;
      const double mine = static_cast<double>(room_before[share[q + 1]] - room_before[share[q]]);
      EXPECT_NEAR(mine, rooms / threads, static_cast<double>(largest))
          << threads << " threads, share " << q;
    }
  }
}

// The split a run records for the thread model: each thread count's largest share of the list
// slots over the mean, at least 1 and at most the thread count, growing as shares shrink to a
// few groups.
TEST(NeighbourList, ThreadSplitCountersLieBetweenOneAndTheThreadCount) {
  if (const Availability a = test::availability_of("nlist_hwy"); !a.available)
    GTEST_SKIP() << a.reason;
  const Scene scene = test::reference_scene("textbook_19136");
  const Params params = make_params(scene);
  std::vector<std::pair<std::string, double>> counters;
  run_steps(resolve_choice("nlist_hwy", "affinity", 1), params, generate_particles(scene), 3, 0,
            &counters);
  int found = 0;
  double previous = 1;
  for (int threads : kThreadSplitCounts)
    for (const auto& [name, value] : counters)
      if (name == "affinity_split_" + std::to_string(threads) + "_threads") {
        ++found;
        EXPECT_GE(value, 1.0) << name;
        EXPECT_LE(value, threads) << name;
        EXPECT_GE(value, previous - 0.05) << name;  // more threads, no better split than fewer
        previous = value;
      }
  EXPECT_EQ(found, static_cast<int>(kThreadSplitCounts.size()));
}

}  // namespace
}  // namespace mps
