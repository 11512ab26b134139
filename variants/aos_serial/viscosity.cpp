// aos_serial viscosity + gravity (textbook VscTrm): a_i = A1 sum (u_j - u_i) w + g, fluid i.
#include "variants/aos_serial/kernels.hpp"

namespace mps::aos_serial {

void viscosity(AosState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.p.size());
  const double* pos = s.p.pos.data();
  const double* vel = s.p.vel.data();
  const int* type = s.p.type.data();
  double* acc = s.p.acc.data();
  for (int i = 0; i < n; ++i) {
    if (type[i] != kFluid) continue;
    const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
    const double uxi = vel[3 * i], uyi = vel[3 * i + 1], uzi = vel[3 * i + 2];
    double sx = 0.0, sy = 0.0, sz = 0.0;
    for_each_candidate(s, xi, yi, zi, [&](int j) {
      const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
      const double dist2 = dx * dx + dy * dy + dz * dz;
      if (in_range(dist2, p.re2) && j != i && type[j] != kGhost)
        viscosity_pair(dist2, p.re, vel[3 * j] - uxi, vel[3 * j + 1] - uyi, vel[3 * j + 2] - uzi,
                       sx, sy, sz);
    });
    acc[3 * i] = sx * p.A1 + p.gravity[0];
    acc[3 * i + 1] = sy * p.A1 + p.gravity[1];
    acc[3 * i + 2] = sz * p.A1 + p.gravity[2];
  }
}

}  // namespace mps::aos_serial
