// soa_avx512 pressure (MkPrs): number density over 8 gathered candidates a step.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {

void pressure(SoaState& s) {
  const Params& p = s.params;
  store_soa_pressures(s, [&](int i) {
    const double ni = simd::number_density(
        p.re, p.re2, [&](auto&& add) { for_each_block(s, i, s.x[i], s.y[i], s.z[i], add); });
    return pressure_of(ni, p.n0, p.A2, p.density);
  });
}

}  // namespace mps::soa_avx512
