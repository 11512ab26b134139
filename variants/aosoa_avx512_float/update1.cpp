// aosoa_avx512_float provisional update (UpPcl1), u += (a + g) dt, in the mode's per-particle
// precision (float in fp32, so positions are stored in float), mirrored into each slot.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/common/aosoa_kernels.hpp"
#include "variants/common/update_arithmetic.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void update1_impl(AosoaFloatState<M>& s) {
  const UpdateArithmetic<Real<M>> step(s.params);
  update_fluid_particles(s, [&](double* x, double* u, const double* a) {
    for (int k = 0; k < 3; ++k) u[k] = step.accelerated(u[k], a[k], k);
    for (int k = 0; k < 3; ++k) x[k] = step.moved(x[k], u[k]);
  });
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(update1)

}  // namespace mps::aosoa_avx512_float
