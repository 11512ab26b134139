// aosoa_avx512 provisional update (UpPcl1), u += (a + g) dt, on the AoS arrays, mirrored into
// each slot.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {

void update1(AosoaState& s) {
  const Params& p = s.params;
  const double dt = p.dt;
  const double* g = p.gravity.data();
  update_fluid_particles(s, [&](double* x, double* u, const double* a) {
    for (int k = 0; k < 3; ++k) u[k] += (a[k] + g[k]) * dt;
    for (int k = 0; k < 3; ++k) x[k] += u[k] * dt;
  });
}

}  // namespace mps::aosoa_avx512
