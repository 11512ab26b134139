// Generation on integer lattice indices (exact counts, order) and the bucket build
// (every neighbour within re is among the 27-bucket candidates).
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "kernels/particles.hpp"
#include "kernels/reference.hpp"
#include "tests/test_helpers.hpp"
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps {
namespace {

TEST(Generation, ReferenceSceneCountsAreExact) {
  struct Want {
    const char* scene;
    std::size_t fluid, wall;
  };
  for (const Want& w :
       {Want{"textbook_19136", 3380, 15756}, Want{"dambreak_41352", 14256, 27096}}) {
    ParticleSet p = generate_particles(test::reference_scene(w.scene));
    EXPECT_EQ(p.count(kFluid), w.fluid) << w.scene;
    EXPECT_EQ(p.count(kWall), w.wall) << w.scene;
    EXPECT_EQ(p.size(), w.fluid + w.wall) << w.scene;
  }
}

TEST(Generation, FluidLatticeDimensions) {
  struct Want {
    const char* scene;
    std::size_t nx, ny, nz;
  };
  for (const Want& w : {Want{"textbook_19136", 13, 10, 26}, Want{"dambreak_41352", 18, 22, 36}}) {
    ParticleSet p = generate_particles(test::reference_scene(w.scene));
    std::set<long> xs, ys, zs;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.type[i] == kFluid) {
        xs.insert(std::lround(p.pos[3 * i] / 0.02));
        ys.insert(std::lround(p.pos[3 * i + 1] / 0.02));
        zs.insert(std::lround(p.pos[3 * i + 2] / 0.02));
      }
    EXPECT_EQ(xs.size(), w.nx) << w.scene;
    EXPECT_EQ(ys.size(), w.ny) << w.scene;
    EXPECT_EQ(zs.size(), w.nz) << w.scene;
    EXPECT_EQ(*xs.begin(), 0);
    EXPECT_EQ(*zs.begin(), 0);
  }
}

TEST(Generation, WallCountFormulaForOtherTanks) {
  // wall = (Nx+6)(Ny+6)(Nz+6) - Nx Ny (Nz+3) for three wall layers and an open top.
  for (auto [nx, ny, nz] : {std::array{7, 3, 5}, std::array{15, 10, 20}, std::array{30, 1, 2}}) {
    nlohmann::json j = {
        {"name", "w"},
        {"spacing", 0.01},
        {"tank", {{"length", nx * 0.01}, {"width", ny * 0.01}, {"height", nz * 0.01}}},
        {"wall_layers", 3},
        {"columns", {{{"min", {0, 0, 0}}, {"max", {0.01, ny * 0.01, 0.01}}}}},
        {"time", {{"dt", 1e-4}, {"end", 1e-3}, {"output_interval", 1e-3}}}};
    ParticleSet p = generate_particles(parse_scene(j.dump(), "w.json"));
    const long want =
        static_cast<long>(nx + 6) * (ny + 6) * (nz + 6) - static_cast<long>(nx) * ny * (nz + 3);
    EXPECT_EQ(static_cast<long>(p.count(kWall)), want) << nx << " " << ny << " " << nz;
    EXPECT_EQ(static_cast<long>(p.count(kFluid)), 2L * ny * 2);  // x and z: 0 and 0.01
  }
}

// The size check before generation counts from the geometry alone; generation is the
// brute-force reference: random tanks, lids, layers and overlapping columns touching walls.
TEST(Generation, SizeEstimateCountsExactlyWhatGenerationMakes) {
  std::mt19937 rng(20261220);
  auto cells = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int trial = 0; trial < 60; ++trial) {
    const double l0 = 0.01;
    const int n[3] = {cells(1, 14), cells(1, 9), cells(1, 12)};
    nlohmann::json columns = nlohmann::json::array();
    for (int c = cells(1, 4); c > 0; --c) {
      nlohmann::json lo = nlohmann::json::array(), hi = nlohmann::json::array();
      for (int a = 0; a < 3; ++a) {
        const int i = cells(0, n[a] - 1), j = cells(i + 1, n[a]);
        lo.push_back(i * l0), hi.push_back(j * l0);
      }
      columns.push_back({{"min", lo}, {"max", hi}});
    }
    nlohmann::json j = {{"name", "e"},
                        {"spacing", l0},
                        {"tank",
                         {{"length", n[0] * l0},
                          {"width", n[1] * l0},
                          {"height", n[2] * l0},
                          {"closed_top", cells(0, 1) == 1}}},
                        {"wall_layers", cells(1, 4)},
                        {"headroom_layers", cells(0, 12)},
                        {"columns", columns},
                        {"time", {{"dt", 1e-4}, {"end", 1e-3}, {"output_interval", 1e-3}}}};
    SCOPED_TRACE(j.dump());
    const Scene scene = parse_scene(j.dump(), "e.json");
    const SceneSize size = estimate_size(scene);
    const ParticleSet p = generate_particles(scene);
    EXPECT_EQ(size.fluid, static_cast<long long>(p.count(kFluid)));
    EXPECT_EQ(size.wall, static_cast<long long>(p.count(kWall)));
    EXPECT_EQ(size.buckets, make_params(scene).buckets);
  }
}

TEST(Generation, TooLargeAScaleIsRefusedBeforeBuilding) {
  Scene s = test::reference_scene("dambreak_41352");
  s.expect_fluid.reset(), s.expect_wall.reset();
  s.spacing /= 10;  // about 15 million particles, above the default limit
  const SceneSize size = estimate_size(s);
  EXPECT_GT(size.particles(), 10'000'000);
  EXPECT_LT(size.particles(), 20'000'000);
  try {
    generate_particles(s);
    FAIL() << "generated " << size.particles() << " particles";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(size.fluid) + " fluid"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-particles"), std::string::npos) << e.what();
  }
  EXPECT_THROW(make_params(s), SceneError);
}

TEST(Generation, InsideTestUsesIndicesNotRoundedFloats) {
  // 0.3 / 0.02 = 14.999999999999998 in floating point: the column still has 16 layers.
  nlohmann::json j = {{"name", "f"},
                      {"spacing", 0.02},
                      {"tank", {{"length", 0.4}, {"width", 0.04}, {"height", 0.4}}},
                      {"wall_layers", 1},
                      {"columns", {{{"min", {0, 0, 0}}, {"max", {0.06, 0.04, 0.3}}}}},
                      {"time", {{"dt", 1e-4}, {"end", 1e-3}, {"output_interval", 1e-3}}}};
  ParticleSet p = generate_particles(parse_scene(j.dump(), "f.json"));
  EXPECT_EQ(p.count(kFluid), 4u * 2u * 16u);
}

TEST(Generation, NumberedInLatticeOrderZThenYThenX) {
  ParticleSet p = generate_particles(test::reference_scene("textbook_19136"));
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double* a = &p.pos[3 * (i - 1)];
    const double* b = &p.pos[3 * i];
    const bool ordered =
        a[2] < b[2] || (a[2] == b[2] && (a[1] < b[1] || (a[1] == b[1] && a[0] < b[0])));
    ASSERT_TRUE(ordered) << "particle " << i;
  }
  EXPECT_DOUBLE_EQ(p.pos[0], -0.06);
  EXPECT_DOUBLE_EQ(p.pos[2], -0.06);
}

TEST(Generation, ClosedTopAddsALid) {
  Scene s = test::reference_scene("hydrostatic");
  ParticleSet p = generate_particles(s);
  const auto n = s.cells();
  const long open_wall = static_cast<long>(n[0] + 6) * (n[1] + 6) * (n[2] + 6) -
                         static_cast<long>(n[0]) * n[1] * (n[2] + 3);
  EXPECT_EQ(static_cast<long>(p.count(kWall)), open_wall + static_cast<long>(n[0]) * n[1] * 3);
}

// Candidates from the bucket build must include every brute-force neighbour.
void expect_buckets_complete(const Params& params, const ParticleSet& state) {
  AosState s;
  s.params = params;
  s.load(state);
  aos::build_buckets(s);
  std::size_t in_buckets = 0;
  for (int b = 0; b < params.buckets; ++b)
    for (int j = s.bucket_first[b]; j != -1; j = s.next[j]) {
      ASSERT_NE(state.type[j], kGhost) << "ghost " << j << " in a bucket";
      ASSERT_EQ(bucket_of(params, state.pos[3 * j], state.pos[3 * j + 1], state.pos[3 * j + 2]), b);
      ++in_buckets;
    }
  EXPECT_EQ(in_buckets, state.size() - state.count(kGhost));
  std::size_t pairs = 0;
  for (int i = 0; i < static_cast<int>(state.size()); ++i) {
    if (state.type[i] == kGhost) continue;
    std::set<int> candidates;
    for_each_candidate(s, state.pos[3 * i], state.pos[3 * i + 1], state.pos[3 * i + 2],
                       [&](int j) { candidates.insert(j); });
    for (int j : reference::neighbours(state, i, params.re2)) {
      ASSERT_TRUE(candidates.count(j)) << "neighbour " << j << " of " << i << " missed";
      ++pairs;
    }
  }
  EXPECT_GT(pairs, 0u);
}

TEST(Buckets, EveryNeighbourIsACandidateInClouds) {
  for (auto spec :
       {reference::CloudSpec{.jitter = 0.0}, reference::CloudSpec{.jitter = 0.45, .seed = 3},
        reference::CloudSpec{.random = true, .seed = 5}}) {
    reference::Cloud c = reference::make_cloud(spec);
    expect_buckets_complete(c.params, c.state);
  }
}

TEST(Buckets, EveryNeighbourIsACandidateInTheTextbookScene) {
  Scene s = test::reference_scene("textbook_19136");
  expect_buckets_complete(make_params(s), generate_particles(s));
}

}  // namespace
}  // namespace mps
