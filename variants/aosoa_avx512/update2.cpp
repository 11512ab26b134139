// aosoa_avx512 correction (UpPcl2) on the AoS arrays, mirrored into each slot.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {

void update2(AosoaState& s) {
  const double dt = s.params.dt;
  update_fluid_particles(s, [&](double* x, double* u, const double* a) {
    for (int k = 0; k < 3; ++k) u[k] += a[k] * dt;
    for (int k = 0; k < 3; ++k) x[k] += a[k] * dt * dt;
  });
}

}  // namespace mps::aosoa_avx512
