// nlist_avx512's particle moves lane by lane: update1's move (UpPcl1), the domain test, the
// bucket of each lane; leaving the domain as a ghost (nlist_moves.hpp). AVX-512 translation
// units only.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "variants/common/avx512.hpp"
#include "variants/common/nlist_moves.hpp"
#include "variants/common/nlist_schedule.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {
namespace {

// outside_domain lane by lane: the lanes of m whose point lies outside the domain box (NaN
// counts as outside).
inline __mmask8 outside_domain_lanes(const Params& p, __mmask8 m, __m512d x, __m512d y, __m512d z) {
  const __m512d* axes[3] = {&x, &y, &z};
  __mmask8 inside = m;
  for (int a = 0; a < 3; ++a) {
    inside = _mm512_mask_cmp_pd_mask(inside, *axes[a], _mm512_set1_pd(p.domain_max[a]), _CMP_LE_OQ);
    inside = _mm512_mask_cmp_pd_mask(inside, *axes[a], _mm512_set1_pd(p.domain_min[a]), _CMP_GE_OQ);
  }
  return static_cast<__mmask8>(m & ~inside);
}

// bucket_of lane by lane (inside the domain the truncation is a floor).
inline __m256i bucket_of_lanes(const Params& p, __m512d x, __m512d y, __m512d z) {
  const __m512d inv_edge = _mm512_set1_pd(p.bucket_edge_inv);
  const auto coord = [&](__m512d v, int a) {
    const __m256i c = _mm512_cvttpd_epi32(
        _mm512_mul_pd(_mm512_sub_pd(v, _mm512_set1_pd(p.domain_min[a])), inv_edge));
    return _mm256_add_epi32(c, _mm256_set1_epi32(1));
  };
  return _mm256_add_epi32(
      _mm256_add_epi32(_mm256_mullo_epi32(coord(z, 2), _mm256_set1_epi32(p.nbxy)),
                       _mm256_mullo_epi32(coord(y, 1), _mm256_set1_epi32(p.nbx))),
      coord(x, 0));
}

using nlist_moves::leave;

// update1's move (UpPcl1) of the `fluid` lanes of the 8 particles from k: u += (a + g) dt;
// x += u dt; a = 0, the reference's operations (kernels/reference.cpp) lane by lane in the same
// order, so the same bits; those that leave the domain become ghosts.
inline void provisional_move_lanes(NlistState& s, int k, __mmask8 fluid) {
  const Params& p = s.params;
  const __m512d dt = _mm512_set1_pd(p.dt), zero = _mm512_setzero_pd();
  double* const velocity[3] = {s.u.data() + k, s.v.data() + k, s.w.data() + k};
  double* const position[3] = {s.x.data() + k, s.y.data() + k, s.z.data() + k};
  double* const acceleration[3] = {s.ax.data() + k, s.ay.data() + k, s.az.data() + k};
  __m512d moved[3];
  for (int a = 0; a < 3; ++a) {
    const __m512d gained = _mm512_mul_pd(
        _mm512_add_pd(_mm512_maskz_loadu_pd(fluid, acceleration[a]), _mm512_set1_pd(p.gravity[a])),
        dt);
    const __m512d u = _mm512_add_pd(_mm512_maskz_loadu_pd(fluid, velocity[a]), gained);
    moved[a] = _mm512_add_pd(_mm512_maskz_loadu_pd(fluid, position[a]), _mm512_mul_pd(u, dt));
    _mm512_mask_storeu_pd(velocity[a], fluid, u);
    _mm512_mask_storeu_pd(position[a], fluid, moved[a]);
    _mm512_mask_storeu_pd(acceleration[a], fluid, zero);
  }
  for (__mmask8 leaving = outside_domain_lanes(p, fluid, moved[0], moved[1], moved[2]); leaving;
       leaving &= static_cast<__mmask8>(leaving - 1))
    leave(s, k + __builtin_ctz(leaving));
}

}  // namespace
}  // namespace mps::nlist_avx512
