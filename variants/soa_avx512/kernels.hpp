// soa_avx512: the layout's own kernels (compiled with -mavx512f); the bucket build is the
// shared cell list, the rest TableSolver's defaults.
#pragma once

#include "variants/soa_avx512/state.hpp"

namespace mps::soa_avx512 {

void viscosity(SoaState& s);
void update1(SoaState& s);
void collision(SoaState& s);
void pressure(SoaState& s);
void pressure_gradient(SoaState& s);
void update2(SoaState& s);

}  // namespace mps::soa_avx512
