// aos_omp: the textbook AoS code's own kernels in OpenMP loops (the bucket build is
// variants/common's, the rest TableSolver's defaults).
#pragma once

#include "variants/common/aos_state.hpp"

namespace mps::aos_omp {

void viscosity(AosState& s);
void update1(AosState& s);
void collision(AosState& s);
void pressure(AosState& s);
void pressure_gradient(AosState& s);
void update2(AosState& s);

}  // namespace mps::aos_omp
