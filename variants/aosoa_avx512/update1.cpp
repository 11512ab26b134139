// aosoa_avx512 provisional update (UpPcl1), u += (a + g) dt, x += u dt, on the AoS arrays in the
// state's per-particle precision (float in fp32, so positions are stored in float), mirrored
// into each slot.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_kernels.hpp"
#include "variants/common/update_arithmetic.hpp"

namespace mps::aosoa_avx512 {
namespace {

template <class State>
void update1_on(State& s) {
  const UpdateArithmetic<typename State::Result> step(s.params);
  update_fluid_particles(s, [&](double* x, double* u, const double* a) {
    for (int k = 0; k < 3; ++k) u[k] = step.accelerated(u[k], a[k], k);
    for (int k = 0; k < 3; ++k) x[k] = step.moved(x[k], u[k]);
  });
}

}  // namespace

MPS_DEFINE_AOSOA_KERNEL(update1)

}  // namespace mps::aosoa_avx512
