// soa_avx512 correction (UpPcl2): u += a dt; x += a dt^2; a = 0; out-of-domain check.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"

namespace mps::soa_avx512 {

void update2(SoaState& s) {
  const double dt = s.params.dt;
  update_soa_fluid_particles(s, [&](int i) {
    s.u[i] += s.ax[i] * dt, s.v[i] += s.ay[i] * dt, s.w[i] += s.az[i] * dt;
    s.x[i] += s.ax[i] * dt * dt, s.y[i] += s.ay[i] * dt * dt, s.z[i] += s.az[i] * dt * dt;
  });
}

}  // namespace mps::soa_avx512
