// nlist_avx512_mixed neighbour walks: nlist_avx512's padded lists, two slots a step on 16 float
// lanes (slot t in lanes 0-7, slot t + 1 in lanes 8-15, the group's 8 particles in both
// halves), each value pair fetched by one 64-bit gather of 8 and split by two permutes.
// Ghosts sit at +inf, so no distance to them is inside any radius. AVX-512 translation units only.
#pragma once

#include "variants/common/avx512_float.hpp"
#include "variants/nlist_avx512/list_walk.hpp"
#include "variants/nlist_avx512/moves.hpp"
#include "variants/nlist_avx512/wall_sums.hpp"
#include "variants/nlist_avx512_mixed/state.hpp"

namespace mps::nlist_avx512_mixed {
namespace {

using nlist_avx512::commit_staged_velocities;
using nlist_avx512::for_groups;
using nlist_avx512::group_pressure;
using nlist_avx512::group_targets;
using nlist_avx512::prepare_claims;
using nlist_avx512::walk_fluid_groups;
using nlist_avx512::without_dry_walls;

// The first and second floats of 16 pairs.
struct Pair {
  __m512 a, b;
};

// The group's own pairs (8 particles from k0), each half holding all 8.
inline Pair own_pairs(const float* pairs, int k0) {
  const __m512 v = _mm512_load_ps(pairs + 2 * k0);
  const __m512i first = _mm512_set_epi32(14, 12, 10, 8, 6, 4, 2, 0, 14, 12, 10, 8, 6, 4, 2, 0);
  return {_mm512_permutexvar_ps(first, v),
          _mm512_permutexvar_ps(_mm512_add_epi32(first, _mm512_set1_epi32(1)), v)};
}

// One register of candidates (a list slot per lane, or neighbours of one particle) and their
// separations from the target particles; the live lanes hold a candidate.
struct CandidateBatch {
  __m512i idx;     // sorted indices: slot t's 8 in lanes 0-7, slot t + 1's in lanes 8-15
  __mmask16 live;  // lanes holding an entry
  __m512 dx, dy, dz, dist2;
  __m512 second;  // the second float of the z array's pair (w or P) of each live entry
};

// Pairs of the entries in m: two 8-lane 64-bit gathers, then lane l takes the pair of entry l.
inline Pair gather_pairs(const CandidateBatch& b, __mmask16 m, const float* pairs) {
  const __m512 lo = _mm512_castsi512_ps(_mm512_mask_i32gather_epi64(
      _mm512_setzero_si512(), static_cast<__mmask8>(m), _mm512_castsi512_si256(b.idx), pairs, 8));
  const __m512 hi = _mm512_castsi512_ps(
      _mm512_mask_i32gather_epi64(_mm512_setzero_si512(), static_cast<__mmask8>(m >> 8),
                                  _mm512_extracti64x4_epi64(b.idx, 1), pairs, 8));
  const __m512i first = _mm512_set_epi32(30, 28, 26, 24, 22, 20, 18, 16, 14, 12, 10, 8, 6, 4, 2, 0);
  return {_mm512_permutex2var_ps(lo, first, hi),
          _mm512_permutex2var_ps(lo, _mm512_add_epi32(first, _mm512_set1_epi32(1)), hi)};
}

// Lane l plus lane l + 8: the sum over both slots a step walked, 8 particles.
inline __m256 fold(__m512 v) {
  return _mm256_add_ps(_mm512_castps512_ps256(v),
                       _mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(v), 1)));
}

inline __m512d fold_to_double(__m512 v) {
  return _mm512_cvtps_pd(fold(v));
}

// The (z, P) pairs of group g: z from zw, P_l (rounded) into float 2l + 1.
inline void store_z_pressure(NlistMixedState& s, int g, __m512d prs) {
  const __m512i odd = _mm512_set_epi32(7, 7, 6, 6, 5, 5, 4, 4, 3, 3, 2, 2, 1, 1, 0, 0);
  const __m512 pf = _mm512_permutexvar_ps(odd, _mm512_castps256_ps512(_mm512_cvtpd_ps(prs)));
  _mm512_store_ps(s.zp.data() + 16 * g,
                  _mm512_mask_blend_ps(0xAAAA, _mm512_load_ps(s.zw.data() + 16 * g), pf));
}

// Walks the padded lists of group g two slots at a time: the lanes in `targets` whose slot
// holds a neighbour (not the padding, not past the last slot) are live; z taken from z_pairs
// (zw or zp), whose second floats come along in CandidateBatch::second.
template <class F>
inline void for_each_slot_pair(const NlistMixedState& s, int g, __mmask8 targets,
                               const float* z_pairs, F&& f) {
  const int k0 = 8 * g;
  const Pair own = own_pairs(s.xy.data(), k0);
  const __m512 zi = own_pairs(z_pairs, k0).a;
  const __m512i self = _mm512_add_epi32(
      _mm512_set1_epi32(k0), _mm512_set_epi32(7, 6, 5, 4, 3, 2, 1, 0, 7, 6, 5, 4, 3, 2, 1, 0));
  const __m512 floor2 = _mm512_set1_ps(static_cast<float>(s.params.min_dist2));
  const unsigned lanes8 = targets & s.lane_mask;
  const __mmask16 lanes = static_cast<__mmask16>(lanes8 | (lanes8 << 8));
  const int* slot = s.ell.data() + s.ell_offset[g];
  for (int t = 0, slots = s.ell_length[g]; t < slots; t += 2, slot += 16) {
    const __mmask16 have = t + 1 < slots ? 0xFFFF : 0x00FF;
    CandidateBatch b;
    b.idx = _mm512_maskz_loadu_epi32(have, slot);
    b.live = _mm512_mask_cmpneq_epi32_mask(lanes & have, b.idx, self);
    const Pair pos = gather_pairs(b, b.live, s.xy.data()), zs = gather_pairs(b, b.live, z_pairs);
    b.dx = _mm512_sub_ps(pos.a, own.a);
    b.dy = _mm512_sub_ps(pos.b, own.b);
    b.dz = _mm512_sub_ps(zs.a, zi);
    b.second = zs.b;
    b.dist2 = simd16::separation2(b.dx, b.dy, b.dz, floor2);
    f(b);
  }
}

}  // namespace
}  // namespace mps::nlist_avx512_mixed
