// aosoa_avx512_float: one function per kernel of the table, for each precision mode
// (compiled with -mavx512f).
#pragma once

#include <type_traits>

#include "kernels/kernel_table.hpp"
#include "variants/aosoa_avx512_float/state.hpp"

namespace mps::aosoa_avx512_float {

// Plain overloads, one per mode (template instances would be weak symbols, which an AVX-512
// object must not define: see tests/check_isa_isolation.sh).
#define MPS_DECLARE_KERNEL(id, ...)             \
  void id(AosoaFloatState<FloatMode::fp32>& s); \
  void id(AosoaFloatState<FloatMode::mixed>& s);
MPS_KERNELS(MPS_DECLARE_KERNEL)
#undef MPS_DECLARE_KERNEL

// Each kernel's .cpp writes id_impl<M> once and defines both overloads with this.
#define MPS_DEFINE_FLOAT_KERNEL(id)                                       \
  void id(AosoaFloatState<FloatMode::fp32>& s) { id##_impl(s); } \
  void id(AosoaFloatState<FloatMode::mixed>& s) { id##_impl(s); }


}  // namespace mps::aosoa_avx512_float
