// aos_serial provisional update (textbook UpPcl1): u += a dt; x += u dt; a = 0; fluid only.
#include "variants/aos_serial/kernels.hpp"

namespace mps::aos_serial {

void update1(AosState& s) {
  const double dt = s.params.dt;
  const int n = static_cast<int>(s.p.size());
  double* pos = s.p.pos.data();
  double* vel = s.p.vel.data();
  double* acc = s.p.acc.data();
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] != kFluid) continue;
    for (int k = 0; k < 3; ++k) vel[3 * i + k] += acc[3 * i + k] * dt;
    for (int k = 0; k < 3; ++k) pos[3 * i + k] += vel[3 * i + k] * dt;
    for (int k = 0; k < 3; ++k) acc[3 * i + k] = 0.0;
    make_ghost_if_outside(s, i);
  }
}

}  // namespace mps::aos_serial
