// soa_avx512: the layout's own kernels, one overload per state (double, and the two float
// modes), compiled with -mavx512f; the bucket build is the shared cell list, the rest
// TableSolver's defaults.
#pragma once

#include "variants/soa_avx512/state.hpp"

namespace mps::soa_avx512 {

// Plain overloads, one per state (template instances would be weak symbols, which an AVX-512
// object must not define: see tests/check_isa_isolation.sh).
#define MPS_DECLARE_SOA_KERNEL(id)            \
  void id(SoaState& s);                       \
  void id(SoaFloatState<FloatMode::fp32>& s); \
  void id(SoaFloatState<FloatMode::mixed>& s);
MPS_DECLARE_SOA_KERNEL(viscosity)
MPS_DECLARE_SOA_KERNEL(update1)
MPS_DECLARE_SOA_KERNEL(collision)
MPS_DECLARE_SOA_KERNEL(pressure)
MPS_DECLARE_SOA_KERNEL(pressure_gradient)
MPS_DECLARE_SOA_KERNEL(update2)
#undef MPS_DECLARE_SOA_KERNEL

// Each kernel's .cpp writes id_on<State> once, lane type and precision taken from the state
// (State::Lane, State::Result), and defines the three overloads with this.
#define MPS_DEFINE_SOA_KERNEL(id)               \
  void id(SoaState& s) {                        \
    id##_on(s);                                 \
  }                                             \
  void id(SoaFloatState<FloatMode::fp32>& s) {  \
    id##_on(s);                                 \
  }                                             \
  void id(SoaFloatState<FloatMode::mixed>& s) { \
    id##_on(s);                                 \
  }

}  // namespace mps::soa_avx512
