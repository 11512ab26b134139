// A scene: tank, water columns, time stepping and physical constants, parsed strictly from JSON.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mps {

// Bad input: names the file, the key and the rule that was broken (exit code 2).
class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& file, const std::string& key, const std::string& rule);
  const std::string file, key, rule;
};

// Input bounds: numbers whose squares stay finite, counts an int holds, file-safe names.
inline constexpr double kLargestNumber = 1e100;
inline constexpr long kMaxCount = 2147483647;    // 2^31 - 1
inline constexpr double kMaxLatticeCells = 1e6;  // spacings along one tank axis
inline constexpr std::size_t kMaxSceneName = 64;

// Empty when name is safe as a file name (it names output frames): 1 to 64 of letters, digits,
// '_', '-', '.', starting with a letter or digit; else the rule it breaks.
std::string scene_name_problem(const std::string& name);

struct Box {
  std::array<double, 3> min{}, max{};
};

struct Physics {                        // textbook values unless the scene overrides them
  double sound_speed = 22.0;            // c, m/s
  double kinematic_viscosity = 1.0e-6;  // nu, m^2/s
  double density = 1000.0;              // rho, fluid and wall, kg/m^3
  std::array<double, 3> gravity{0.0, 0.0, -9.8};
  double radius_ratio = 2.1;     // re / l0
  double collision_ratio = 0.9;  // rlim / l0
  double restitution = 0.2;      // e; the textbook's COL is 1 + e
  double bucket_margin = 0.1;    // bucket edge = re (1 + margin)
  // Terms a scene may switch off ("terms": {"viscosity": false}); an off term's kernel is not
  // run at all. Gravity, pressure and the updates are the scheme itself and always on.
  bool viscosity_term = true;
  bool collision_term = true;
  // Walls with no fluid within re have pressure exactly 0 (kernels/dry_walls.hpp): with
  // "skip_dry_walls": true the pressure kernel sets it without walking their neighbours.
  bool skip_dry_walls = false;
};

struct Scene {
  std::string name, description;
  std::filesystem::path source;  // the file it came from
  double spacing = 0.0;          // l0, m
  std::array<double, 3> tank{};  // interior length (x), width (y), height (z), m
  bool closed_top = false;       // a lid of wall layers on top of the tank
  int wall_layers = 0;
  int headroom_layers = 30;  // domain box extends this many l0 above the tank
  std::vector<Box> columns;  // water, as boxes inside the tank (tank coordinates)
  // Where the tank's inner lower corner sits in space (default the origin): moves the whole
  // scene, particles and domain box, to test that precision does not depend on position.
  std::array<double, 3> origin{};
  double dt = 0.0, end_time = 0.0, output_interval = 0.0;
  Physics physics;
  std::optional<long> expect_fluid, expect_wall;  // counts the generator must reproduce

  long steps() const;                // end_time / dt, exact
  long output_every() const;         // output_interval / dt, exact
  std::array<int, 3> cells() const;  // tank / spacing, exact: Nx, Ny, Nz
};

// Parse and validate; throws SceneError.
Scene parse_scene(const std::string& json_text, const std::string& file_label);
Scene load_scene_file(const std::filesystem::path& path);

// A name is looked up in the scenes directory (with .json added); anything with a '/' or
// ending in .json is a path.
Scene load_scene(const std::string& name_or_path, const std::filesystem::path& scenes_dir);

}  // namespace mps
