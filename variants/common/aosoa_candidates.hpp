// One register of AoSoA candidates, for both lane widths of the aosoa_avx512 family.
// AVX-512 translation units only (internal linkage, as variants/common/avx512.hpp).
#pragma once

#include <immintrin.h>

#include <cstddef>

namespace mps {
namespace {

// A block's group of lanes and their separations from the target particle; the live lanes hold
// a particle that is not i and still in the domain.
template <class V, class Mask>
struct AosoaCandidates {
  std::size_t group;  // offset of the group's x in block_pos / block_vel
  long slot;          // global slot of lane 0 (block_prs, slot_index)
  Mask live;
  V dx, dy, dz, dist2;
};

}  // namespace
}  // namespace mps
