// aosoa_avx512_float: the layout's own kernels for each precision mode (compiled with
// -mavx512f); the bucket counts and the relocation into the blocks are
// variants/common/aosoa_blocks.hpp's, pressure_output TableSolver's default.
#pragma once

#include "variants/aosoa_avx512_float/state.hpp"

namespace mps::aosoa_avx512_float {

// Plain overloads, one per mode (template instances would be weak symbols, which an AVX-512
// object must not define: see tests/check_isa_isolation.sh).
#define MPS_DECLARE_FLOAT_KERNEL(id)            \
  void id(AosoaFloatState<FloatMode::fp32>& s); \
  void id(AosoaFloatState<FloatMode::mixed>& s);
MPS_DECLARE_FLOAT_KERNEL(viscosity)
MPS_DECLARE_FLOAT_KERNEL(update1)
MPS_DECLARE_FLOAT_KERNEL(collision)
MPS_DECLARE_FLOAT_KERNEL(pressure)
MPS_DECLARE_FLOAT_KERNEL(pressure_gradient)
MPS_DECLARE_FLOAT_KERNEL(update2)
#undef MPS_DECLARE_FLOAT_KERNEL

// Each kernel's .cpp writes id_impl<M> once and defines both overloads with this.
#define MPS_DEFINE_FLOAT_KERNEL(id)               \
  void id(AosoaFloatState<FloatMode::fp32>& s) {  \
    id##_impl(s);                                 \
  }                                               \
  void id(AosoaFloatState<FloatMode::mixed>& s) { \
    id##_impl(s);                                 \
  }

}  // namespace mps::aosoa_avx512_float
