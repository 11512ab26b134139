// nlist_avx512 provisional update (UpPcl1): u += (a + g) dt; x += u dt; a = 0; out-of-domain
// check; then the state sorted by bucket and the lists built where the fluid now is.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

void update1(NlistState& s) {
  const Params& p = s.params;
  const double dt = p.dt;
  const double* g = p.gravity.data();
  const int n = s.live;
#pragma omp parallel for schedule(static)
  for (int k = s.walls(); k < n; ++k) {  // walls never move: sorted first
    if (s.type[k] != kFluid) continue;
    s.u[k] += (s.ax[k] + g[0]) * dt, s.v[k] += (s.ay[k] + g[1]) * dt, s.w[k] += (s.az[k] + g[2]) * dt;
    s.x[k] += s.u[k] * dt, s.y[k] += s.v[k] * dt, s.z[k] += s.w[k] * dt;
    s.ax[k] = s.ay[k] = s.az[k] = 0.0;
    if (outside_domain(p, s.x[k], s.y[k], s.z[k])) leave(s, k);
  }
  s.moved = true;
  s.fluid_density_ready = false;
  // Sorted and listed where collision, pressure and the gradient will see them: those walks need
  // no skin, and the next step's viscosity sees them moved by update2's a dt^2 only.
  sort_by_bucket(s);
  build_lists(s);
  s.sorted_in_update1 = true;
}

}  // namespace mps::nlist_avx512
