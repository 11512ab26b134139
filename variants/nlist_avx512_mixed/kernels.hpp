// nlist_avx512_mixed: one function per kernel of the table (compiled with -mavx512f).
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/nlist_avx512_mixed/state.hpp"

namespace mps::nlist_avx512_mixed {

// The table's kernels (variant.cpp's kernel table names those it has code for).
using State = NlistMixedState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

// Writes the float pairs (x, y), (z, w), (u, v) of the non-ghosts from the double state (the
// walls' once, after their sort), so zp's z needs rewriting (bucket.cpp).
void pack(NlistMixedState& s);
// pack() if the positions, or with `velocities` also the velocities, are stale.
void ensure_pairs(NlistMixedState& s, bool velocities);

// simd16::inverse_distance on n values (for the accuracy test; n a multiple of 16).
void inverse_distances(const float* dist2, float* out, int n);

}  // namespace mps::nlist_avx512_mixed
