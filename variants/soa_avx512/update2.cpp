// soa_avx512 correction (UpPcl2): u += a dt; x += a dt^2; a = 0; out-of-domain check;
// in the state's per-particle precision (float in fp32), the float mirrors refreshed.
#include "variants/common/soa_kernels.hpp"
#include "variants/common/update_arithmetic.hpp"
#include "variants/soa_avx512/kernels.hpp"

namespace mps::soa_avx512 {
namespace {

template <class State>
void update2_on(State& s) {
  const UpdateArithmetic<typename State::Result> step(s.params);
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

MPS_DEFINE_SOA_KERNEL(update2)

}  // namespace mps::soa_avx512
