// soa_avx512_float provisional update (UpPcl1), u += (a + g) dt, in the mode's per-particle
// precision (float in fp32, so positions are stored in float), mirrored for the gathers.
#include "variants/common/avx512_float_updates.hpp"
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512_float/kernels.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void update1_impl(SoaFloatState<M>& s) {
  const UpdateArithmetic<Real<M>> step(s.params);
  update_soa_fluid_particles(s, [&](int i) {
    s.u[i] = step.accelerated(s.u[i], s.ax[i], 0);
    s.v[i] = step.accelerated(s.v[i], s.ay[i], 1);
    s.w[i] = step.accelerated(s.w[i], s.az[i], 2);
    s.x[i] = step.moved(s.x[i], s.u[i]);
    s.y[i] = step.moved(s.y[i], s.v[i]);
    s.z[i] = step.moved(s.z[i], s.w[i]);
  });
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(update1)

}  // namespace mps::soa_avx512_float
