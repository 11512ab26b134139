// soa_avx512_float: one function per kernel of the table, overloaded per precision mode
// (compiled with -mavx512f).
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/soa_avx512_float/state.hpp"

namespace mps::soa_avx512_float {

// Plain overloads, one per mode (template instances would be weak symbols, which an AVX-512
// object must not define: see tests/check_isa_isolation.sh).
#define MPS_DECLARE_KERNEL(id, ...)           \
  void id(SoaFloatState<FloatMode::fp32>& s); \
  void id(SoaFloatState<FloatMode::mixed>& s);
MPS_KERNELS(MPS_DECLARE_KERNEL)
#undef MPS_DECLARE_KERNEL

// Each kernel's .cpp writes id_impl<M> once and defines both overloads with this.
#define MPS_DEFINE_SOA_FLOAT_KERNEL(id)                                \
  void id(SoaFloatState<FloatMode::fp32>& s) { id##_impl(s); } \
  void id(SoaFloatState<FloatMode::mixed>& s) { id##_impl(s); }

}  // namespace mps::soa_avx512_float
