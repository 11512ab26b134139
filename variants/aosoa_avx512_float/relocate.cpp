// aosoa_avx512_float relocation (the paper's Figure 3 in 16 lanes): each non-ghost particle, in
// id order, takes the next slot of its bucket; positions rounded to float (mixed: relative to
// the bucket's corner), velocities and pressure rounded to float.
#include <algorithm>

#include "variants/aosoa_avx512_float/kernels.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void relocate_impl(AosoaFloatState<M>& s) {
  using State = AosoaFloatState<M>;
  for (int b = 0; b < s.params.buckets; ++b)
    for (int k = s.count[b]; k < s.used[b]; ++k) {
      const long g = static_cast<long>(b) * s.capacity + k;
      const std::size_t off = State::block_offset(g);
      for (int c = 0; c < 3; ++c) s.block_pos[off + 16 * c] = s.block_vel[off + 16 * c] = 0.0f;
      s.block_prs[g] = 0.0f;
      s.slot_index[g] = State::kEmpty;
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
    const std::size_t off = State::block_offset(g);
    for (int c = 0; c < 3; ++c) {
      s.block_pos[off + 16 * c] = s.block_coordinate(s.p.pos[3 * i + c], b, c);
      s.block_vel[off + 16 * c] = static_cast<float>(s.p.vel[3 * i + c]);
    }
    s.block_prs[g] = static_cast<float>(s.p.prs[i]);
    s.slot_index[g] = i;
    s.slot_of[i] = static_cast<int>(g);
  }
  std::copy(s.count.begin(), s.count.end(), s.used.begin());
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(relocate)

}  // namespace mps::aosoa_avx512_float
