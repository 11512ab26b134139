// soa_avx512 provisional update (UpPcl1): u += (a + g) dt; x += u dt; a = 0; out-of-domain check.
#include "variants/soa_avx512/kernels.hpp"

namespace mps::soa_avx512 {

void update1(SoaState& s) {
  const Params& p = s.params;
  const double dt = p.dt;
  const double* g = p.gravity.data();
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.type[i] != kFluid) continue;
    s.u[i] += (s.ax[i] + g[0]) * dt, s.v[i] += (s.ay[i] + g[1]) * dt,
        s.w[i] += (s.az[i] + g[2]) * dt;
    s.x[i] += s.u[i] * dt, s.y[i] += s.v[i] * dt, s.z[i] += s.w[i] * dt;
    s.ax[i] = s.ay[i] = s.az[i] = 0.0;
    if (outside_domain(p, s.x[i], s.y[i], s.z[i])) {
      s.type[i] = kGhost;
      s.p[i] = s.u[i] = s.v[i] = s.w[i] = 0.0;
    }
  }
}

}  // namespace mps::soa_avx512
