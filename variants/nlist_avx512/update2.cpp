// nlist_avx512 correction (UpPcl2): u += a dt; x += a dt^2; a = 0; out-of-domain check.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

void update2(NlistState& s) {
  const double dt = s.params.dt;
  const int n = s.live;
#pragma omp parallel for schedule(static)
  for (int k = s.walls(); k < n; ++k) {  // walls never move: sorted first
    if (s.type[k] != kFluid) continue;
    s.u[k] += s.ax[k] * dt, s.v[k] += s.ay[k] * dt, s.w[k] += s.az[k] * dt;
    s.x[k] += s.ax[k] * dt * dt, s.y[k] += s.ay[k] * dt * dt, s.z[k] += s.az[k] * dt * dt;
    s.ax[k] = s.ay[k] = s.az[k] = 0.0;
    if (outside_domain(s.params, s.x[k], s.y[k], s.z[k])) leave(s, k);
  }
  s.moved = true;
  s.fluid_density_ready = false;
}

}  // namespace mps::nlist_avx512
