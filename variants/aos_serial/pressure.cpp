// aos_serial pressure (textbook MkPrs): number density, then P = rho A2 (n - n0) if n > n0.
#include "variants/aos_serial/kernels.hpp"

namespace mps::aos_serial {

void pressure(AosState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.p.size());
  const double* pos = s.p.pos.data();
  const int* type = s.p.type.data();
  double* prs = s.p.prs.data();
  for (int i = 0; i < n; ++i) {
    if (type[i] == kGhost) continue;
    const double xi = pos[3 * i], yi = pos[3 * i + 1], zi = pos[3 * i + 2];
    double ni = 0.0;
    for_each_candidate(s, xi, yi, zi, [&](int j) {
      const double dx = pos[3 * j] - xi, dy = pos[3 * j + 1] - yi, dz = pos[3 * j + 2] - zi;
      const double dist2 = dx * dx + dy * dy + dz * dz;
      if (in_range(dist2, p.re2) && j != i && type[j] != kGhost)
        ni += number_density_pair(dist2, p.re);
    });
    prs[i] = pressure_of(ni, p.n0, p.A2, p.density);
  }
}

}  // namespace mps::aos_serial
