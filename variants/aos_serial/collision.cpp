// aos_serial collision (textbook ChkCol): Jacobi-style damping of approaching pairs closer
// than rlim; new velocities are staged in acc, as the textbook does, then copied to u.
#include "variants/aos_serial/kernels.hpp"

namespace mps::aos_serial {

void collision(AosState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.p.size());
  const double* pos = s.p.pos.data();
  double* vel = s.p.vel.data();
  const int* type = s.p.type.data();
  double* acc = s.p.acc.data();
  // Fluid and wall share one density, so m_j / (m_i + m_j) is the same for every pair.
  const double mass = collision_mass(p.collision_coefficient, p.density, p.density);
  for (int i = 0; i < n; ++i) {
    if (type[i] != kFluid) continue;
    const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
    const double uxi = vel[3 * i], uyi = vel[3 * i + 1], uzi = vel[3 * i + 2];
    double vx = uxi, vy = uyi, vz = uzi;
    for_each_candidate(s, xi, yi, zi, [&](int j) {
      const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
      const double dist2 = dx * dx + dy * dy + dz * dz;
      if (in_range(dist2, p.rlim2) && j != i && type[j] != kGhost)
        collision_pair(dx, dy, dz, dist2, uxi - vel[3 * j], uyi - vel[3 * j + 1],
                       uzi - vel[3 * j + 2], mass, vx, vy, vz);
    });
    acc[3 * i] = vx;
    acc[3 * i + 1] = vy;
    acc[3 * i + 2] = vz;
  }
  for (int i = 0; i < n; ++i) {
    if (type[i] != kFluid) continue;
    for (int k = 0; k < 3; ++k) vel[3 * i + k] = acc[3 * i + k];
  }
}

}  // namespace mps::aos_serial
