// aosoa_avx512: the layout's own kernels (compiled with -mavx512f); the bucket counts and the
// relocation into the blocks are variants/common/aosoa_blocks.hpp's, pressure_output
// TableSolver's default.
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/aosoa_avx512/state.hpp"

namespace mps::aosoa_avx512 {

// The table's kernels (variant.cpp's kernel table names those it has code for).
using State = AosoaState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

}  // namespace mps::aosoa_avx512
