// Shared test helpers: locating the source tree's scenes.
#pragma once

#include <filesystem>

#include "kernels/scene.hpp"

namespace mps::test {

inline std::filesystem::path scenes_dir() { return std::filesystem::path(MPS_SOURCE_DIR) / "scenes"; }
inline Scene reference_scene(const char* name) { return load_scene(name, scenes_dir()); }

}  // namespace mps::test
