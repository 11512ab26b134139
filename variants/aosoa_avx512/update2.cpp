// aosoa_avx512 correction (UpPcl2), u += a dt, x += a dt^2, on the AoS arrays in the
// state's per-particle precision (float in fp32, so positions are stored in float), mirrored
// into each slot.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_kernels.hpp"
#include "variants/common/update_arithmetic.hpp"

namespace mps::aosoa_avx512 {
namespace {

template <class State>
void update2_on(State& s) {
  const UpdateArithmetic<typename State::Result> step(s.params);
  update_fluid_particles(s, [&](double* x, double* u, const double* a) {
    for (int k = 0; k < 3; ++k) u[k] = step.corrected_velocity(u[k], a[k]);
    for (int k = 0; k < 3; ++k) x[k] = step.corrected_position(x[k], a[k]);
  });
}

}  // namespace

MPS_DEFINE_AOSOA_KERNEL(update2)

}  // namespace mps::aosoa_avx512
