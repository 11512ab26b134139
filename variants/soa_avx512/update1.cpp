// soa_avx512 provisional update (UpPcl1): u += (a + g) dt; x += u dt; a = 0; out-of-domain check;
// in the state's per-particle precision (float in fp32), the float mirrors refreshed.
#include "variants/common/soa_kernels.hpp"
#include "variants/common/update_arithmetic.hpp"
#include "variants/soa_avx512/kernels.hpp"

namespace mps::soa_avx512 {
namespace {

template <class State>
void update1_on(State& s) {
  const UpdateArithmetic<typename State::Result> step(s.params);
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

MPS_DEFINE_SOA_KERNEL(update1)

}  // namespace mps::soa_avx512
