// aos_serial pressure gradient (textbook PrsGrdTrm): two neighbour passes, the local minimum
// pressure first, then a_i = (A3 / rho) sum (P_j - Pmin_i) d w / r^2, fluid i.
#include "variants/aos_serial/kernels.hpp"

namespace mps::aos_serial {

void pressure_gradient(AosState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.p.size());
  const double* pos = s.p.pos.data();
  const double* prs = s.p.prs.data();
  const int* type = s.p.type.data();
  double* acc = s.p.acc.data();
  const double inv_density = 1.0 / p.density;
  for (int i = 0; i < n; ++i) {
    if (type[i] != kFluid) continue;
    const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
    double pmin = prs[i];
    for_each_candidate(s, xi, yi, zi, [&](int j) {
      const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
      const double dist2 = dx * dx + dy * dy + dz * dz;
      if (in_range(dist2, p.re2) && j != i && type[j] != kGhost && prs[j] < pmin) pmin = prs[j];
    });
    double sx = 0.0, sy = 0.0, sz = 0.0;
    for_each_candidate(s, xi, yi, zi, [&](int j) {
      const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
      const double dist2 = dx * dx + dy * dy + dz * dz;
      if (in_range(dist2, p.re2) && j != i && type[j] != kGhost)
        pressure_gradient_pair(dx, dy, dz, dist2, p.re, prs[j] - pmin, sx, sy, sz);
    });
    acc[3 * i] = sx * inv_density * p.A3;
    acc[3 * i + 1] = sy * inv_density * p.A3;
    acc[3 * i + 2] = sz * inv_density * p.A3;
  }
}

}  // namespace mps::aos_serial
