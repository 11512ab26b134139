// soa_avx512_float correction (UpPcl2) in the mode's per-particle precision, mirrored.
#include "variants/soa_avx512_float/kernels.hpp"
#include "variants/soa_avx512_float/neighbours.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void update2_impl(SoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const R dt = static_cast<R>(p.dt);
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.type[i] != kFluid) continue;
    const R a[3] = {static_cast<R>(s.ax[i]), static_cast<R>(s.ay[i]), static_cast<R>(s.az[i])};
    s.u[i] = static_cast<R>(s.u[i]) + a[0] * dt, s.v[i] = static_cast<R>(s.v[i]) + a[1] * dt,
    s.w[i] = static_cast<R>(s.w[i]) + a[2] * dt;
    s.x[i] = static_cast<R>(s.x[i]) + a[0] * dt * dt,
    s.y[i] = static_cast<R>(s.y[i]) + a[1] * dt * dt,
    s.z[i] = static_cast<R>(s.z[i]) + a[2] * dt * dt;
    s.ax[i] = s.ay[i] = s.az[i] = 0.0;
    if (outside_domain(p, s.x[i], s.y[i], s.z[i])) leave(s, i);
    s.mirror(i);
  }
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(update2)

}  // namespace mps::soa_avx512_float
