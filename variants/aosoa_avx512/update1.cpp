// aosoa_avx512 provisional update (UpPcl1), u += (a + g) dt, on the AoS arrays, mirrored into
// each slot.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"

namespace mps::aosoa_avx512 {

void update1(AosoaState& s) {
  const Params& p = s.params;
  const double dt = p.dt;
  const double* g = p.gravity.data();
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] != kFluid) continue;
    double *x = &s.p.pos[3 * i], *u = &s.p.vel[3 * i], *a = &s.p.acc[3 * i];
    for (int k = 0; k < 3; ++k) u[k] += (a[k] + g[k]) * dt;
    for (int k = 0; k < 3; ++k) x[k] += u[k] * dt;
    for (int k = 0; k < 3; ++k) a[k] = 0.0;
    if (outside_domain(p, x[0], x[1], x[2])) {
      s.p.type[i] = kGhost;
      s.p.prs[i] = u[0] = u[1] = u[2] = 0.0;
    }
    mirror(s, i);
  }
}

}  // namespace mps::aosoa_avx512
