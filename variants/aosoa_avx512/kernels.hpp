// aosoa_avx512: the layout's own kernels, one overload per state (double, and the two float
// modes), compiled with -mavx512f; the bucket counts and the relocation into the blocks are
// variants/common/aosoa_blocks.hpp's, pressure_output TableSolver's default.
#pragma once

#include "variants/aosoa_avx512/state.hpp"
#include "variants/common/state_overloads.hpp"

namespace mps::aosoa_avx512 {

#define MPS_DECLARE_AOSOA_KERNEL(id) MPS_DECLARE_FOR_STATES(id, AosoaState, AosoaFloatState)
MPS_LAYOUT_KERNELS(MPS_DECLARE_AOSOA_KERNEL)
#undef MPS_DECLARE_AOSOA_KERNEL

// Each kernel's .cpp writes id_on<State> once, lane type and precision taken from the state
// (State::Lane, State::Result), and defines the three overloads with this.
#define MPS_DEFINE_AOSOA_KERNEL(id) MPS_DEFINE_FOR_STATES(id, AosoaState, AosoaFloatState)

}  // namespace mps::aosoa_avx512
