// mps info: particle counts, domain, buckets and constants of a scene.
#include <iostream>
#include <memory>

#include "harness/commands/command.hpp"
#include "harness/scene_info.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"

namespace mps::commands {

namespace {

struct InfoArgs {
  std::string scene;
  bool json = false;
};

int info(const InfoArgs& a) {
  Scene s = load_scene(a.scene, scenes_dir());
  ParticleSet p = generate_particles(s);
  SceneInfo facts = scene_info(s, p);
  if (a.json)
    std::cout << to_json(s, facts).dump(2) << "\n";
  else
    std::cout << to_text(s, facts);
  return kOk;
}

}  // namespace

Command add_info(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  auto* sub = app.add_subcommand("info", "particle counts, domain, buckets, constants of a scene");
  sub->add_option("--scene", args->scene, "scene name (in scenes/) or path")->required();
  sub->add_flag("--json", args->json, "print JSON");
  return {sub, [args] { return info(*args); }};
}

}  // namespace mps::commands
