// aosoa_avx512: one function per kernel of the table (compiled with -mavx512f).
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/aosoa_avx512/state.hpp"

namespace mps::aosoa_avx512 {

#define MPS_DECLARE_KERNEL(id, ...) void id(AosoaState& s);
MPS_KERNELS(MPS_DECLARE_KERNEL)
#undef MPS_DECLARE_KERNEL

}  // namespace mps::aosoa_avx512
