// aosoa_avx512: the layout's own kernels, one overload per state (double, and the two float
// modes), compiled with -mavx512f; the bucket counts and the relocation into the blocks are
// variants/common/aosoa_blocks.hpp's, pressure_output TableSolver's default.
#pragma once

#include "variants/aosoa_avx512/state.hpp"

namespace mps::aosoa_avx512 {

// Plain overloads, one per state (template instances would be weak symbols, which an AVX-512
// object must not define: see tests/check_isa_isolation.sh).
#define MPS_DECLARE_AOSOA_KERNEL(id)            \
  void id(AosoaState& s);                       \
  void id(AosoaFloatState<FloatMode::fp32>& s); \
  void id(AosoaFloatState<FloatMode::mixed>& s);
MPS_DECLARE_AOSOA_KERNEL(viscosity)
MPS_DECLARE_AOSOA_KERNEL(update1)
MPS_DECLARE_AOSOA_KERNEL(collision)
MPS_DECLARE_AOSOA_KERNEL(pressure)
MPS_DECLARE_AOSOA_KERNEL(pressure_gradient)
MPS_DECLARE_AOSOA_KERNEL(update2)
#undef MPS_DECLARE_AOSOA_KERNEL

// Each kernel's .cpp writes id_on<State> once, lane type and precision taken from the state
// (State::Lane, State::Result), and defines the three overloads with this.
#define MPS_DEFINE_AOSOA_KERNEL(id)               \
  void id(AosoaState& s) {                        \
    id##_on(s);                                   \
  }                                               \
  void id(AosoaFloatState<FloatMode::fp32>& s) {  \
    id##_on(s);                                   \
  }                                               \
  void id(AosoaFloatState<FloatMode::mixed>& s) { \
    id##_on(s);                                   \
  }

}  // namespace mps::aosoa_avx512
