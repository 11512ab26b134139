// aosoa_avx512_float correction (UpPcl2) in the mode's per-particle precision, mirrored into
// each slot.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/common/aosoa_kernels.hpp"
#include "variants/common/update_arithmetic.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void update2_impl(AosoaFloatState<M>& s) {
  const UpdateArithmetic<Real<M>> step(s.params);
  update_fluid_particles(s, [&](double* x, double* u, const double* a) {
    for (int k = 0; k < 3; ++k) u[k] = step.corrected_velocity(u[k], a[k]);
    for (int k = 0; k < 3; ++k) x[k] = step.corrected_position(x[k], a[k]);
  });
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(update2)

}  // namespace mps::aosoa_avx512_float
