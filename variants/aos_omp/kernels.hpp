// aos_omp: the textbook AoS code's own kernels in OpenMP loops (the bucket build is
// variants/common's, the rest TableSolver's defaults).
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/common/aos_state.hpp"

namespace mps::aos_omp {

// The table's kernels (variant.cpp's kernel table names those it has code for).
using State = AosState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

}  // namespace mps::aos_omp
