// What `mps info` reports about a scene: counts, domain, buckets, constants, stability numbers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "kernels/scene.hpp"

namespace mps {

struct SceneInfo {
  std::size_t total, fluid, wall;
  Params params;
  long steps, output_every;
  double u_max;  // sqrt(2 g H) of the tallest column, the surge's velocity scale
  double acoustic_courant, flow_courant, viscous_number, mach;
  double memory_bytes;        // the reference layout: state arrays plus buckets
  double memory_bound_bytes;  // estimate_size: the bound mps holds every scene to before building
};

SceneInfo scene_info(const Scene& scene, const ParticleSet& particles);
nlohmann::json to_json(const Scene& scene, const SceneInfo& info);
std::string to_text(const Scene& scene, const SceneInfo& info);

// Build facts recorded wherever results are written.
nlohmann::json build_json();

}  // namespace mps
