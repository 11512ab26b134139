// The kernels of a layout family with a double state and float states of both modes (the
// soa_avx512 and aosoa_avx512 families): one plain overload per state, each calling the
// kernel's id_on<State> template written once. Plain overloads, not template instances: those
// would be weak symbols, which an AVX-512 object must not define (tests/check_isa_isolation.sh).
#pragma once

#include "variants/common/float_mode.hpp"

// The kernels each such family writes itself (the rest are shared or TableSolver's defaults).
#define MPS_LAYOUT_KERNELS(X) \
  X(viscosity) X(update1) X(collision) X(pressure) X(pressure_gradient) X(update2)

// Declares id for DoubleState, FloatState<FloatMode::fp32> and FloatState<FloatMode::mixed>.
#define MPS_DECLARE_FOR_STATES(id, DoubleState, FloatState) \
  void id(DoubleState& s);                                  \
  void id(FloatState<FloatMode::fp32>& s);                  \
  void id(FloatState<FloatMode::mixed>& s);

// Defines them, each as id_on(s).
#define MPS_DEFINE_FOR_STATES(id, DoubleState, FloatState) \
  void id(DoubleState& s) {                                \
    id##_on(s);                                            \
  }                                                        \
  void id(FloatState<FloatMode::fp32>& s) {                \
    id##_on(s);                                            \
  }                                                        \
  void id(FloatState<FloatMode::mixed>& s) {               \
    id##_on(s);                                            \
  }
