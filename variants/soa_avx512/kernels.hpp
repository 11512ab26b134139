// soa_avx512: one function per kernel of the table (compiled with -mavx512f).
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/soa_avx512/state.hpp"

namespace mps::soa_avx512 {

#define MPS_DECLARE_KERNEL(id, ...) void id(SoaState& s);
MPS_KERNELS(MPS_DECLARE_KERNEL)
#undef MPS_DECLARE_KERNEL

}  // namespace mps::soa_avx512
