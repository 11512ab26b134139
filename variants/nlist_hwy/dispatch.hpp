// Highway dispatch of the list variants: each kernel translation unit compiles its <kernel>_on
// once per Highway target (foreach_target.h) and exports the table; the kernel itself calls the
// entry of the solver's target (its index chosen once, when the solver is made: state.cpp).
#pragma once

#include <hwy/highway.h>

// In namespace ns (the one whose HWY_NAMESPACE holds kernel_on): the export table and kernel.
#define MPS_HWY_DISPATCHED(ns, State, kernel)       \
  namespace ns {                                    \
  HWY_EXPORT(kernel##_on);                          \
  void kernel(State& s) {                           \
    HWY_DISPATCH_TABLE(kernel##_on)[s.dispatch](s); \
  }                                                 \
  }
