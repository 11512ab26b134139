// aosoa_avx512_float provisional update (UpPcl1), u += (a + g) dt, in the mode's per-particle
// precision (float in fp32, so positions are stored in float), mirrored into each slot.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/aosoa_avx512_float/neighbours.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void update1_impl(AosoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const R dt = static_cast<R>(p.dt);
  const R g[3] = {static_cast<R>(p.gravity[0]), static_cast<R>(p.gravity[1]),
                  static_cast<R>(p.gravity[2])};
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] != kFluid) continue;
    double *x = &s.p.pos[3 * i], *u = &s.p.vel[3 * i], *a = &s.p.acc[3 * i];
    for (int k = 0; k < 3; ++k) u[k] = static_cast<R>(u[k]) + (static_cast<R>(a[k]) + g[k]) * dt;
    for (int k = 0; k < 3; ++k) x[k] = static_cast<R>(x[k]) + static_cast<R>(u[k]) * dt;
    for (int k = 0; k < 3; ++k) a[k] = 0.0;
    if (outside_domain(p, x[0], x[1], x[2])) {
      s.p.type[i] = kGhost;
      s.p.prs[i] = u[0] = u[1] = u[2] = 0.0;
    }
    mirror(s, i);
  }
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(update1)

}  // namespace mps::aosoa_avx512_float
