// soa_avx512_float correction (UpPcl2) in the mode's per-particle precision, mirrored.
#include "variants/common/avx512_float_updates.hpp"
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512_float/kernels.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void update2_impl(SoaFloatState<M>& s) {
  const UpdateArithmetic<Real<M>> step(s.params);
  update_soa_fluid_particles(s, [&](int i) {
    s.u[i] = step.corrected_velocity(s.u[i], s.ax[i]);
    s.v[i] = step.corrected_velocity(s.v[i], s.ay[i]);
    s.w[i] = step.corrected_velocity(s.w[i], s.az[i]);
    s.x[i] = step.corrected_position(s.x[i], s.ax[i]);
    s.y[i] = step.corrected_position(s.y[i], s.ay[i]);
    s.z[i] = step.corrected_position(s.z[i], s.az[i]);
  });
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(update2)

}  // namespace mps::soa_avx512_float
