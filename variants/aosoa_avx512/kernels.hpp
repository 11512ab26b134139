// aosoa_avx512: the layout's own kernels (compiled with -mavx512f); the bucket counts and the
// relocation into the blocks are variants/common/aosoa_blocks.hpp's, pressure_output
// TableSolver's default.
#pragma once

#include "variants/aosoa_avx512/state.hpp"

namespace mps::aosoa_avx512 {

void viscosity(AosoaState& s);
void update1(AosoaState& s);
void collision(AosoaState& s);
void pressure(AosoaState& s);
void pressure_gradient(AosoaState& s);
void update2(AosoaState& s);

}  // namespace mps::aosoa_avx512
