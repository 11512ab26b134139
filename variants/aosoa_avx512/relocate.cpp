// aosoa_avx512 relocation (the paper's Figure 3): each non-ghost particle, in id order, takes
// the next slot of its bucket: index, x8 y8 z8 position and velocity blocks, pressure.
#include <algorithm>

#include "variants/aosoa_avx512/kernels.hpp"

namespace mps::aosoa_avx512 {

void relocate(AosoaState& s) {
  // Slots filled last step beyond this step's count become empty again (0 and -1).
  for (int b = 0; b < s.params.buckets; ++b)
    for (int k = s.count[b]; k < s.used[b]; ++k) {
      const long g = static_cast<long>(b) * s.capacity + k;
      const std::size_t off = AosoaState::block_offset(g);
      for (int c = 0; c < 3; ++c) s.block_pos[off + 8 * c] = s.block_vel[off + 8 * c] = 0.0;
      s.block_prs[g] = 0.0;
      s.slot_index[g] = AosoaState::kEmpty;
    }
  std::fill(s.fill.begin(), s.fill.end(), 0);
  const int n = static_cast<int>(s.size());
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) {
      s.slot_of[i] = -1;
      continue;
    }
    const int b = s.particle_bucket[i];
    const long g = static_cast<long>(b) * s.capacity + s.fill[b]++;
    const std::size_t off = AosoaState::block_offset(g);
    for (int c = 0; c < 3; ++c) {
      s.block_pos[off + 8 * c] = s.p.pos[3 * i + c];
      s.block_vel[off + 8 * c] = s.p.vel[3 * i + c];
    }
    s.block_prs[g] = s.p.prs[i];
    s.slot_index[g] = i;
    s.slot_of[i] = static_cast<int>(g);
  }
  std::copy(s.count.begin(), s.count.end(), s.used.begin());
}

}  // namespace mps::aosoa_avx512
