// soa_avx512_float provisional update (UpPcl1), u += (a + g) dt, in the mode's per-particle
// precision (float in fp32, so positions are stored in float), mirrored for the gathers.
#include "variants/soa_avx512_float/kernels.hpp"
#include "variants/soa_avx512_float/neighbours.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void update1_impl(SoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const R dt = static_cast<R>(p.dt);
  const R g[3] = {static_cast<R>(p.gravity[0]), static_cast<R>(p.gravity[1]),
                  static_cast<R>(p.gravity[2])};
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.type[i] != kFluid) continue;
    s.u[i] = static_cast<R>(s.u[i]) + (static_cast<R>(s.ax[i]) + g[0]) * dt;
    s.v[i] = static_cast<R>(s.v[i]) + (static_cast<R>(s.ay[i]) + g[1]) * dt;
    s.w[i] = static_cast<R>(s.w[i]) + (static_cast<R>(s.az[i]) + g[2]) * dt;
    s.x[i] = static_cast<R>(s.x[i]) + static_cast<R>(s.u[i]) * dt;
    s.y[i] = static_cast<R>(s.y[i]) + static_cast<R>(s.v[i]) * dt;
    s.z[i] = static_cast<R>(s.z[i]) + static_cast<R>(s.w[i]) * dt;
    s.ax[i] = s.ay[i] = s.az[i] = 0.0;
    if (outside_domain(p, s.x[i], s.y[i], s.z[i])) leave(s, i);
    s.mirror(i);
  }
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(update1)

}  // namespace mps::soa_avx512_float
