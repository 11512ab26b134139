// soa_avx512: the layout's own kernels (compiled with -mavx512f); the bucket build is the
// shared cell list, the rest TableSolver's defaults.
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/soa_avx512/state.hpp"

namespace mps::soa_avx512 {

// The table's kernels (variant.cpp's kernel table names those it has code for).
using State = SoaState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

}  // namespace mps::soa_avx512
