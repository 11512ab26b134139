// nlist_avx512's list walk: the padded lists of 8 particles at a time, one lane each (no
// reduction across lanes, no loop exit per particle), indices loaded and coordinates gathered
// (the sorted layout keeps them close in memory). No type test: ghosts sit at +inf, so no
// distance to them is inside any radius. AVX-512 translation units only.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "variants/common/avx512.hpp"
#include "variants/common/nlist_schedule.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {
namespace {

// One register of candidates (a list slot per lane, or neighbours of one particle) and their
// separations from the target particles; the live lanes hold a candidate.
struct CandidateBatch {
  __m256i idx;    // sorted indices of the 8 entries
  __mmask8 live;  // lanes holding an entry
  __m512d dx, dy, dz, dist2;
};

inline __m512d gather(const CandidateBatch& b, __mmask8 m, const double* a) {
  return _mm512_mask_i32gather_pd(_mm512_setzero_pd(), m, b.idx, a, 8);
}

// The particles of group g (8g .. 8g + 7, one lane each) that a kernel works for: non-ghosts
// (all = true) or fluid only, within the live range.
inline __mmask8 group_targets(const NlistState& s, int g, bool all) {
  const int k0 = 8 * g;
  const __mmask16 tail = static_cast<__mmask16>(simd::tail_mask(s.live - k0));
  const __m512i type = _mm512_maskz_loadu_epi32(tail, s.type.data() + k0);
  const __mmask16 m = all ? _mm512_mask_cmpneq_epi32_mask(tail, type, _mm512_set1_epi32(kGhost))
                          : _mm512_mask_cmpeq_epi32_mask(tail, type, _mm512_set1_epi32(kFluid));
  return static_cast<__mmask8>(m);
}

using nlist_schedule::claim_chunks;
using nlist_schedule::commit_staged_velocities;
using nlist_schedule::first_fluid_group;
using nlist_schedule::for_groups;
using nlist_schedule::my_part;
using nlist_schedule::prepare_claims;
using nlist_schedule::shares_apply;
using nlist_schedule::without_dry_walls;  // as bits: an __mmask8 of them

// Inside a parallel region (prepare_claims first): body(g, fluid lanes) for each group holding
// fluid, by for_groups; no barrier after.
template <class Body>
inline void for_fluid_groups(NlistState& s, Body&& body) {
  const int groups = (s.live + 7) / 8;
  for_groups(s, first_fluid_group(s), groups, [&](int g) {
    const __mmask8 fluid = group_targets(s, g, false);
    if (fluid) body(g, fluid);
  });
}

// The fluid's groups in a parallel region of their own: body(g, fluid lanes) for each group
// holding fluid.
template <class Body>
inline void walk_fluid_groups(NlistState& s, Body&& body) {
  prepare_claims(s, omp_get_max_threads());
#pragma omp parallel
  for_fluid_groups(s, body);
}

// As walk_fluid_groups, then after() on every thread once every group is done (it may hold
// work-shared loops).
template <class Body, class After>
inline void walk_fluid_groups(NlistState& s, Body&& body, After&& after) {
  prepare_claims(s, omp_get_max_threads());
#pragma omp parallel
  {
    for_fluid_groups(s, body);
#pragma omp barrier
    after();
  }
}

// pressure_of lane by lane on the number densities ni: (n - n0) A2 rho on the lanes of `wet`
// where n > n0, else 0 (and 0 for dry walls).
inline __m512d group_pressure(const Params& p, __mmask8 wet, __m512d ni) {
  const __m512d n0 = _mm512_set1_pd(p.n0);
  const __mmask8 compressed = _mm512_mask_cmp_pd_mask(wet, ni, n0, _CMP_GT_OQ);
  return _mm512_maskz_mul_pd(compressed, _mm512_mul_pd(_mm512_sub_pd(ni, n0), _mm512_set1_pd(p.A2)),
                             _mm512_set1_pd(p.density));
}

// Walks the padded lists of group g, one slot (8 lanes, 8 particles) at a time: the lanes in
// `targets` whose slot holds a neighbour (not the padding) are live; coordinates gathered.
template <class F>
inline void for_each_slot(const NlistState& s, int g, __mmask8 targets, F&& f) {
  const int k0 = 8 * g;
  const __m512d xi = _mm512_maskz_loadu_pd(targets, s.x.data() + k0);
  const __m512d yi = _mm512_maskz_loadu_pd(targets, s.y.data() + k0);
  const __m512d zi = _mm512_maskz_loadu_pd(targets, s.z.data() + k0);
  const __m512i self = _mm512_add_epi32(
      _mm512_set1_epi32(k0), _mm512_set_epi32(0, 0, 0, 0, 0, 0, 0, 0, 7, 6, 5, 4, 3, 2, 1, 0));
  const __m512d floor2 = _mm512_set1_pd(s.params.min_dist2);
  const int* slot = s.ell.data() + s.ell_offset[g];
  const __mmask8 lanes = targets & s.lane_mask;
  // Local copies: a body's whole-register stores may alias anything, and would force reloads.
  const double *const x = s.x.data(), *const y = s.y.data(), *const z = s.z.data();
  for (int t = 0, slots = s.ell_length[g]; t < slots; ++t, slot += 8) {
    CandidateBatch b;
    b.idx = _mm256_load_si256(reinterpret_cast<const __m256i*>(slot));
    b.live = static_cast<__mmask8>(
        _mm512_mask_cmpneq_epi32_mask(lanes, _mm512_castsi256_si512(b.idx), self));
    b.dx = _mm512_sub_pd(gather(b, b.live, x), xi);
    b.dy = _mm512_sub_pd(gather(b, b.live, y), yi);
    b.dz = _mm512_sub_pd(gather(b, b.live, z), zi);
    b.dist2 = simd::separation2(b.dx, b.dy, b.dz, floor2);
    f(b);
  }
}

}  // namespace
}  // namespace mps::nlist_avx512
