// aosoa_avx512_float correction (UpPcl2) in the mode's per-particle precision, mirrored into
// each slot.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/aosoa_avx512_float/neighbours.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void update2_impl(AosoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const R dt = static_cast<R>(p.dt);
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] != kFluid) continue;
    double *x = &s.p.pos[3 * i], *u = &s.p.vel[3 * i], *a = &s.p.acc[3 * i];
    for (int k = 0; k < 3; ++k) u[k] = static_cast<R>(u[k]) + static_cast<R>(a[k]) * dt;
    for (int k = 0; k < 3; ++k) x[k] = static_cast<R>(x[k]) + static_cast<R>(a[k]) * dt * dt;
    for (int k = 0; k < 3; ++k) a[k] = 0.0;
    if (outside_domain(p, x[0], x[1], x[2])) {
      s.p.type[i] = kGhost;
      s.p.prs[i] = u[0] = u[1] = u[2] = 0.0;
    }
    mirror(s, i);
  }
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(update2)

}  // namespace mps::aosoa_avx512_float
