// soa_avx512: the layout's own kernels, one overload per state (double, and the two float
// modes), compiled with -mavx512f; the bucket build is the shared cell list, the rest
// TableSolver's defaults.
#pragma once

#include "variants/common/state_overloads.hpp"
#include "variants/soa_avx512/state.hpp"

namespace mps::soa_avx512 {

#define MPS_DECLARE_SOA_KERNEL(id) MPS_DECLARE_FOR_STATES(id, SoaState, SoaFloatState)
MPS_LAYOUT_KERNELS(MPS_DECLARE_SOA_KERNEL)
#undef MPS_DECLARE_SOA_KERNEL

// Each kernel's .cpp writes id_on<State> once, lane type and precision taken from the state
// (State::Lane, State::Result), and defines the three overloads with this.
#define MPS_DEFINE_SOA_KERNEL(id) MPS_DEFINE_FOR_STATES(id, SoaState, SoaFloatState)

}  // namespace mps::soa_avx512
