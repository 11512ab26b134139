// soa_avx512_float: the layout's own kernels, overloaded per precision mode (compiled with
// -mavx512f); the bucket build is the shared cell list, the rest TableSolver's defaults.
#pragma once

#include "variants/soa_avx512_float/state.hpp"

namespace mps::soa_avx512_float {

// Plain overloads, one per mode (template instances would be weak symbols, which an AVX-512
// object must not define: see tests/check_isa_isolation.sh).
#define MPS_DECLARE_SOA_FLOAT_KERNEL(id)      \
  void id(SoaFloatState<FloatMode::fp32>& s); \
  void id(SoaFloatState<FloatMode::mixed>& s);
MPS_DECLARE_SOA_FLOAT_KERNEL(viscosity)
MPS_DECLARE_SOA_FLOAT_KERNEL(update1)
MPS_DECLARE_SOA_FLOAT_KERNEL(collision)
MPS_DECLARE_SOA_FLOAT_KERNEL(pressure)
MPS_DECLARE_SOA_FLOAT_KERNEL(pressure_gradient)
MPS_DECLARE_SOA_FLOAT_KERNEL(update2)
#undef MPS_DECLARE_SOA_FLOAT_KERNEL

// Each kernel's .cpp writes id_impl<M> once and defines both overloads with this.
#define MPS_DEFINE_SOA_FLOAT_KERNEL(id)         \
  void id(SoaFloatState<FloatMode::fp32>& s) {  \
    id##_impl(s);                               \
  }                                             \
  void id(SoaFloatState<FloatMode::mixed>& s) { \
    id##_impl(s);                               \
  }

}  // namespace mps::soa_avx512_float
