// nlist_avx512's padded (ELLPACK) list format: group g holds the particles 8g .. 8g + 7, one
// SIMD lane each; slot t of lane l is ell[ell_offset[g] + 8 t + l], ell_length[g] slots, each
// lane padded with its own index (NlistState). Lane lists are transposed into it 8 slots at
// a time in registers. AVX-512 translation units only.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "variants/common/avx512.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {
namespace {

// r[l] holds 8 values of lane l; afterwards r[t] holds value t of every lane.
inline void transpose8x8(__m256i (&r)[8]) {
  __m256i t[8], u[8];
  for (int i = 0; i < 8; i += 2) {
    t[i] = _mm256_unpacklo_epi32(r[i], r[i + 1]);
    t[i + 1] = _mm256_unpackhi_epi32(r[i], r[i + 1]);
  }
  for (int i = 0; i < 8; i += 4) {
    u[i] = _mm256_unpacklo_epi64(t[i], t[i + 2]);
    u[i + 1] = _mm256_unpackhi_epi64(t[i], t[i + 2]);
    u[i + 2] = _mm256_unpacklo_epi64(t[i + 1], t[i + 3]);
    u[i + 3] = _mm256_unpackhi_epi64(t[i + 1], t[i + 3]);
  }
  for (int i = 0; i < 4; ++i) {
    r[i] = _mm256_permute2x128_si256(u[i], u[i + 4], 0x20);
    r[i + 4] = _mm256_permute2x128_si256(u[i], u[i + 4], 0x31);
  }
}

// Transposes 8 lane lists (lane l: len[l] entries at from[l]) into `slots` padded slots at
// out, each lane padded with its own index: 8 slots at a time, in registers, all 8 stored (up
// to 7 slots past the end, inside the room of kOverrun: a store loop of variable length
// compiles to a slow rep movs).
inline void transpose_into(int g, const int* const (&from)[8], const int (&len)[8], int slots,
                           int* out) {
  for (int t0 = 0; t0 < slots; t0 += 8) {
    __m256i r[8];
    for (int lane = 0; lane < 8; ++lane) {
      const int have = std::clamp(len[lane] - t0, 0, 8);
      r[lane] = _mm512_castsi512_si256(
          _mm512_mask_loadu_epi32(_mm512_set1_epi32(8 * g + lane),
                                  static_cast<__mmask16>((1u << have) - 1), from[lane] + t0));
    }
    transpose8x8(r);
    for (int t = 0; t < 8; ++t)
      _mm256_store_si256(reinterpret_cast<__m256i*>(out + 8 * (t0 + t)), r[t]);
  }
}

// Transposes group g's lanes from their scratch rows (lane l at row(8g + l)) into the padded
// layout at base + at; returns the slots used.
template <class Row>
inline int pad_group(NlistState& s, int g, const int (&len)[8], Row row, int* out) {
  const int* from[8];
  for (int lane = 0; lane < 8; ++lane) from[lane] = row(8 * g + lane);
  const int slots = *std::max_element(len, len + 8);
  transpose_into(g, from, len, slots, out);
  s.ell_length[g] = slots;
  return slots;
}

}  // namespace
}  // namespace mps::nlist_avx512
