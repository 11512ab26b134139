// Scene parsing: every rule rejects bad input naming the file, the key and the rule.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"
#include "tests/test_helpers.hpp"

namespace mps {
namespace {

using nlohmann::json;

json base_scene() {
  return json::parse(R"({
    "name": "t", "spacing": 0.02,
    "tank": {"length": 0.4, "width": 0.2, "height": 0.4},
    "wall_layers": 3,
    "columns": [{"min": [0, 0, 0], "max": [0.1, 0.2, 0.2]}],
    "time": {"dt": 0.0005, "end": 0.01, "output_interval": 0.005}
  })");
}

// Expects parse failure on `key` with a rule containing `rule_part`.
void expect_rejected(const json& j, const std::string& key, const std::string& rule_part) {
  try {
    parse_scene(j.dump(), "scenes/bad.json");
    FAIL() << "accepted: " << j.dump();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file, "scenes/bad.json");
    EXPECT_EQ(e.key, key) << e.what();
    EXPECT_NE(e.rule.find(rule_part), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("scenes/bad.json"), std::string::npos);
  }
}

TEST(SceneParsing, AcceptsTheBaseScene) {
  Scene s = parse_scene(base_scene().dump(), "x.json");
  EXPECT_EQ(s.steps(), 20);
  EXPECT_EQ(s.output_every(), 10);
  EXPECT_EQ(s.cells(), (std::array<int, 3>{20, 10, 20}));
  EXPECT_DOUBLE_EQ(s.physics.radius_ratio, 2.1);  // textbook default when physics is absent
}

TEST(SceneParsing, RejectsUnknownKeyWithSuggestion) {
  json j = base_scene();
  j["wall_layer"] = 3;
  j.erase("wall_layers");
  expect_rejected(j, "wall_layers", "is required");
  j = base_scene();
  j["tank"]["lenght"] = 0.4;
  expect_rejected(j, "tank.lenght", "did you mean 'length'");
  j = base_scene();
  j["physics"] = {{"sound_sped", 22.0}};
  expect_rejected(j, "physics.sound_sped", "did you mean 'sound_speed'");
  j = base_scene();
  j["colour"] = "blue";
  expect_rejected(j, "colour", "unknown key");
}

TEST(SceneParsing, TermsSwitchOffOnlyWhatTheySay) {
  json j = base_scene();
  EXPECT_TRUE(parse_scene(j.dump(), "x.json").physics.viscosity_term);
  j["physics"] = {{"terms", {{"viscosity", false}}}};
  const Scene s = parse_scene(j.dump(), "x.json");
  EXPECT_FALSE(s.physics.viscosity_term);
  EXPECT_TRUE(s.physics.collision_term);
  j["physics"] = {{"terms", {{"viscosity", "off"}}}};
  expect_rejected(j, "physics.terms.viscosity", "true or false");
  j["physics"] = {{"terms", {{"pressure", false}}}};
  expect_rejected(j, "physics.terms.pressure", "unknown key");
}

TEST(SceneParsing, OriginMovesParticlesAndDomainTogether) {
  json j = base_scene();
  const Scene at_zero = parse_scene(j.dump(), "x.json");
  j["origin"] = {1000.0, -20.0, 3.5};
  const Scene moved = parse_scene(j.dump(), "x.json");
  const ParticleSet a = generate_particles(at_zero), b = generate_particles(moved);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(b.pos[3 * i + k], a.pos[3 * i + k] + moved.origin[k]);
  const Params pa = make_params(at_zero), pb = make_params(moved);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(pb.domain_min[k], pa.domain_min[k] + moved.origin[k]);
    EXPECT_EQ(pb.domain_max[k], pa.domain_max[k] + moved.origin[k]);
  }
  EXPECT_EQ(pb.buckets, pa.buckets);
  j["origin"] = {0.0, 1e9, 0.0};
  expect_rejected(j, "origin", "within 1e7 m");
}

TEST(SceneParsing, RejectsWrongTypes) {
  json j = base_scene();
  j["spacing"] = "0.02";
  expect_rejected(j, "spacing", "must be a number");
  j = base_scene();
  j["wall_layers"] = 2.5;
  expect_rejected(j, "wall_layers", "must be an integer");
  j = base_scene();
  j["tank"] = 3;
  expect_rejected(j, "tank", "must be a JSON object");
  j = base_scene();
  j["columns"][0]["min"] = {0, 0};
  expect_rejected(j, "columns[0].min", "array of 3 numbers");
  j = base_scene();
  j["tank"]["closed_top"] = "yes";
  expect_rejected(j, "tank.closed_top", "true or false");
}

TEST(SceneParsing, RejectsInvalidValues) {
  struct Case {
    const char* pointer;
    json value;
    const char* key;
    const char* rule;
  };
  const Case cases[] = {
      {"/spacing", 0.0, "spacing", "> 0"},
      {"/spacing", -0.02, "spacing", "> 0"},
      {"/time/dt", 0.0, "time.dt", "> 0"},
      {"/time/dt", -1e-4, "time.dt", "> 0"},
      {"/time/end", 0.0103, "time.end", "whole number of time steps"},
      {"/time/output_interval", 0.0, "time.output_interval", "> 0"},
      {"/wall_layers", 0, "wall_layers", "at least 1"},
      {"/tank/length", 0.41, "tank.length", "whole number of spacings"},
      {"/tank/height", -0.4, "tank.height", "> 0"},
      {"/physics", json{{"radius_ratio", 1.0}}, "physics.radius_ratio", "> 1"},
      {"/physics", json{{"radius_ratio", 0.5}}, "physics.radius_ratio", "> 1"},
      {"/physics", json{{"collision_ratio", 2.5}}, "physics.collision_ratio", "below radius_ratio"},
      {"/physics", json{{"restitution", 1.5}}, "physics.restitution", "[0, 1]"},
      {"/physics", json{{"sound_speed", 0}}, "physics.sound_speed", "> 0"},
      {"/physics", json{{"density", -1}}, "physics.density", "> 0"},
      {"/physics", json{{"kinematic_viscosity", -1e-6}}, "physics.kinematic_viscosity", ">= 0"},
      {"/columns/0/max", json{0.5, 0.2, 0.2}, "columns[0].max", "outside the tank"},
      {"/columns/0/min", json{-0.1, 0.0, 0.0}, "columns[0].min", "outside the tank"},
      {"/columns/0/max", json{0.1, 0.2, 0.0}, "columns[0].max", "must exceed min"},
      {"/columns", json::array(), "columns", "non-empty"},
      {"/name", "", "name", "must not be empty"},
      {"/columns/0", json{{"min", {0.001, 0, 0}}, {"max", {0.019, 0.2, 0.2}}}, "columns[0].max",
       "no lattice point"},
      {"/wall_layers", 11, "wall_layers", "at most 10"},
      {"/physics", json{{"bucket_margin", 0.0}}, "physics.bucket_margin", "> 0"},
  };
  for (const Case& c : cases) {
    json j = base_scene();
    j[json::json_pointer(c.pointer)] = c.value;
    SCOPED_TRACE(std::string(c.pointer) + " = " + c.value.dump());
    expect_rejected(j, c.key, c.rule);
  }
}

TEST(SceneParsing, RejectsDuplicateKeys) {
  std::string text = base_scene().dump();
  text.replace(text.find("\"length\""), 0, "\"width\":0.3,");
  try {
    parse_scene(text, "dup.json");
    FAIL() << text;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key, "tank.width") << e.what();
    EXPECT_NE(e.rule.find("twice"), std::string::npos);
  }
}

TEST(SceneParsing, RejectsBadSyntaxAndMissingFiles) {
  try {
    parse_scene("{\"name\": \"t\", ", "broken.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.file, "broken.json");
    EXPECT_NE(e.rule.find("not valid JSON"), std::string::npos);
  }
  EXPECT_THROW(load_scene("no_such_scene", test::scenes_dir()), SceneError);
  EXPECT_THROW(load_scene("/nonexistent/x.json", test::scenes_dir()), SceneError);
}

TEST(SceneParsing, ExpectBlockGuardsGeneratedCounts) {
  json j = base_scene();
  j["expect"] = {{"fluid", 661}};  // 6 x 10 x 11 are generated
  Scene s = parse_scene(j.dump(), "x.json");
  try {
    generate_particles(s);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key, "expect.fluid");
    EXPECT_NE(e.rule.find("the geometry makes 660"), std::string::npos) << e.what();
  }
}

TEST(SceneParsing, SceneByNameOrPath) {
  Scene by_name = load_scene("textbook_19136", test::scenes_dir());
  Scene by_path = load_scene((test::scenes_dir() / "textbook_19136.json").string(), {});
  EXPECT_EQ(by_name.name, "textbook_19136");
  EXPECT_EQ(by_path.name, by_name.name);
  EXPECT_EQ(by_path.steps(), 2000);
}

}  // namespace
}  // namespace mps

namespace mps {
namespace {

// The scaling rules: the generator's lattice holds the counts the textbook's formula puts in the
// expect block (weak: 14,256 R fluid; strong: l0 / 2 and dt / 2, the Courant number kept).
TEST(SceneRules, WidenedAndRefinedDamBreaksMakeTheirExpectedCounts) {
  for (long r : {1, 2, 3}) {
    const Scene s = load_scene("dambreak_41352_y" + std::to_string(r), test::scenes_dir());
    const ParticleSet p = generate_particles(s);
    EXPECT_EQ(static_cast<long>(p.count(kFluid)), 14256 * r);
    EXPECT_EQ(static_cast<long>(p.count(kWall)), 10296 * r + 16800);
    EXPECT_DOUBLE_EQ(s.tank[1], 0.44 * static_cast<double>(r));
  }
  const Scene base = load_scene("dambreak_41352", test::scenes_dir());
  const Scene fine = load_scene("dambreak_41352_fine2", test::scenes_dir());
  const ParticleSet p = generate_particles(fine);
  EXPECT_EQ(p.count(kFluid), 36u * 44u * 71u);
  EXPECT_EQ(static_cast<long>(p.count(kFluid)), *fine.expect_fluid);
  EXPECT_EQ(static_cast<long>(p.count(kWall)), *fine.expect_wall);
  EXPECT_DOUBLE_EQ(fine.spacing, base.spacing / 2);
  EXPECT_DOUBLE_EQ(fine.dt, base.dt / 2);
  EXPECT_EQ(fine.steps(), 2 * base.steps());
}

TEST(SceneRules, RefuseWhatIsNoDamBreakOrNoFactor) {
  EXPECT_THROW(load_scene("hydrostatic_y2", test::scenes_dir()), SceneError);  // closed top
  EXPECT_THROW(load_scene("dambreak_41352_y0", test::scenes_dir()), SceneError);
  EXPECT_THROW(load_scene("hydrostatic_fine2", test::scenes_dir()), SceneError);
  EXPECT_THROW(load_scene("dambreak_41352_fine5000", test::scenes_dir()), SceneError);
  EXPECT_THROW(load_scene("no_such_scene_y2", test::scenes_dir()), SceneError);
}

}  // namespace
}  // namespace mps
