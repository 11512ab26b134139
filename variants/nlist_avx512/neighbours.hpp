// nlist_avx512 neighbour walks: the list of particle k, 8 entries at a time, indices loaded and
// coordinates gathered (the sorted layout keeps them close in memory); masks for the tail.
// No type test: ghosts sit at +inf, so no distance to them is inside any radius. AVX-512
// translation units only.
#pragma once

#include "variants/common/avx512.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {
namespace {

struct Block {
  __m256i idx;    // sorted indices of the 8 entries
  __mmask8 live;  // lanes holding an entry
  __m512d dx, dy, dz, dist2;
};

inline __m512d gather(const Block& b, __mmask8 m, const double* a) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, b.idx, a, 8);
}

template <class F>
inline void for_each_listed(const NlistState& s, int k, F&& f) {
  const int* list = s.list.data();
  const int first = s.list_begin[k], end = s.list_end[k];
  const __m512d xi = _mm512_set1_pd(s.x[k]), yi = _mm512_set1_pd(s.y[k]), zi = _mm512_set1_pd(s.z[k]);
  const __m512d floor2 = _mm512_set1_pd(s.params.min_dist2);
  for (int q = first; q < end; q += 8) {
    Block b;
    const __mmask8 tail = simd::tail_mask(end - q);
    b.idx = _mm512_castsi512_si256(_mm512_maskz_loadu_epi32(static_cast<__mmask16>(tail), list + q));
    b.live = tail & s.lane_mask;
    b.dx = _mm512_sub_pd(gather(b, tail, s.x.data()), xi);
    b.dy = _mm512_sub_pd(gather(b, tail, s.y.data()), yi);
    b.dz = _mm512_sub_pd(gather(b, tail, s.z.data()), zi);
    b.dist2 = simd::separation2(b.dx, b.dy, b.dz, floor2);
    f(b);
  }
}

// On leaving the domain: a ghost at rest, its position kept in left_at, its coordinates far
// away for the neighbour loops.
inline void leave(NlistState& s, int k) {
  s.type[k] = kGhost;
  s.left_at[k] = {s.x[k], s.y[k], s.z[k]};
  s.x[k] = s.y[k] = s.z[k] = NlistState::kFarAway;
  s.p[k] = s.u[k] = s.v[k] = s.w[k] = 0.0;
}

}  // namespace
}  // namespace mps::nlist_avx512
