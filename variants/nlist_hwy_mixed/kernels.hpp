// nlist_hwy_mixed: one function per kernel of the table; the float pairs' upkeep.
#pragma once

#include <cstddef>

#include "kernels/kernel_table.hpp"
#include "variants/nlist_hwy_mixed/state.hpp"

namespace mps::nlist_hwy_mixed {

// The table's kernels (variant.cpp's kernel table names those it has code for).
using State = NlistHwyMixedState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

// Writes the float pairs (x, y), (z, w), (u, v) of the non-ghosts from the double state (the
// walls' once, after their sort).
void pack(NlistHwyMixedState& s);
// pack() if the positions or the order, or with `velocities` also the velocities, are stale.
void ensure_pairs(NlistHwyMixedState& s, bool velocities);

// The walks' float 1/r on n values at the Highway target of dispatch index `dispatch` (for the
// accuracy test; n a multiple of 16).
void inverse_distances(std::size_t dispatch, const float* dist2, float* out, int n);

}  // namespace mps::nlist_hwy_mixed
