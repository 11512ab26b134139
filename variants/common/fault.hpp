// Test-only fault injection, so the tests can prove mps check catches a broken kernel:
// MPS_INJECT_FAULT=drop_lane makes the SIMD neighbour loops ignore their last lane (7 of 8,
// 15 of 16), as a masking bug would. Read once when a solver is made (baseline code); the harness
// warns when it is set.
#pragma once

#include <cstdlib>
#include <string_view>

namespace mps {

inline unsigned char simd_lane_mask() {
  const char* f = std::getenv("MPS_INJECT_FAULT");
  return f && std::string_view(f) == "drop_lane" ? 0x7F : 0xFF;
}

inline unsigned short simd_lane_mask16() {
  return simd_lane_mask() == 0xFF ? 0xFFFF : 0x7FFF;
}

}  // namespace mps
