// nlist_avx512: one function per kernel of the table (compiled with -mavx512f).
#pragma once

#include <vector>

#include "kernels/kernel_table.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {

// The table's kernels (variant.cpp's kernel table names those it has code for).
using State = NlistState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

// The stable counting sort of the bucket kernel, and the full list build of relocate, at the
// positions the particles have now (update1 runs both after moving them). With move_fluid the
// sort's first pass makes update1's move first (one pass over the state instead of two).
void sort_by_bucket(NlistState& s, bool move_fluid = false);
void build_lists(NlistState& s);

// Rebuilds the list when some particle has moved skin / 2 or more since it was built (the
// neighbour kernels call it after the updates moved particles; partial_relist.cpp).
void ensure_list(NlistState& s);

// The full list build (list_build.cpp); sorted_now: every particle is still in the bucket it
// was sorted into, so a bucket's lanes are built together.
void build_list(NlistState& s, bool sorted_now);
// New lists for the particles in `which`, ascending (partial_relist.cpp).
void relist(NlistState& s, const std::vector<int>& which);
// The walls' wall-wall number density, once after their first sort (wall_density.cpp).
void sum_wall_density(NlistState& s);

// simd::inverse_distance on n values (for the accuracy test; n a multiple of 8).
void inverse_distances(const double* dist2, double* out, int n);

}  // namespace mps::nlist_avx512
