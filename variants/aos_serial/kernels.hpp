// aos_serial: the reference variant's own kernels (the bucket build is variants/common's, the
// rest TableSolver's defaults).
#pragma once

#include "variants/common/aos_state.hpp"

namespace mps::aos_serial {

void viscosity(AosState& s);
void update1(AosState& s);
void collision(AosState& s);
void pressure(AosState& s);
void pressure_gradient(AosState& s);
void update2(AosState& s);

}  // namespace mps::aos_serial
