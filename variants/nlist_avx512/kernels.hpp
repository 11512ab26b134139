// nlist_avx512: one function per kernel of the table (compiled with -mavx512f).
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_avx512 {

#define MPS_DECLARE_KERNEL(id, ...) void id(NlistState& s);
MPS_KERNELS(MPS_DECLARE_KERNEL)
#undef MPS_DECLARE_KERNEL

// Rebuilds the list when some particle has moved skin / 2 or more since it was built (the
// neighbour kernels call it after the updates moved particles).
void ensure_list(NlistState& s);

// simd::inverse_distance on n values (for the accuracy test; n a multiple of 8).
void inverse_distances(const double* dist2, double* out, int n);

}  // namespace mps::nlist_avx512
