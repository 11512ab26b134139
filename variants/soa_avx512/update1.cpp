// soa_avx512 provisional update (UpPcl1): u += (a + g) dt; x += u dt; a = 0; out-of-domain check.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"

namespace mps::soa_avx512 {

void update1(SoaState& s) {
  const Params& p = s.params;
  const double dt = p.dt;
  const double* g = p.gravity.data();
  update_soa_fluid_particles(s, [&](int i) {
    s.u[i] += (s.ax[i] + g[0]) * dt, s.v[i] += (s.ay[i] + g[1]) * dt,
        s.w[i] += (s.az[i] + g[2]) * dt;
    s.x[i] += s.u[i] * dt, s.y[i] += s.v[i] * dt, s.z[i] += s.w[i] * dt;
  });
}

}  // namespace mps::soa_avx512
