// aos_omp: the textbook AoS code with OpenMP loops, one function per kernel of the table.
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/common/aos_state.hpp"

namespace mps::aos_omp {

#define MPS_DECLARE_KERNEL(id, ...) void id(AosState& s);
MPS_KERNELS(MPS_DECLARE_KERNEL)
#undef MPS_DECLARE_KERNEL

}  // namespace mps::aos_omp
