// Test-only fault injection, so the tests can prove mps check catches a broken kernel:
// MPS_INJECT_FAULT=drop_lane makes the SIMD neighbour loops ignore lane 7, as a masking bug
// would. Read once when a solver is made (baseline code); the harness warns when it is set.
#pragma once

#include <cstdlib>
#include <string_view>

namespace mps {

inline unsigned char simd_lane_mask() {
  const char* f = std::getenv("MPS_INJECT_FAULT");
  return f && std::string_view(f) == "drop_lane" ? 0x7F : 0xFF;
}

}  // namespace mps
