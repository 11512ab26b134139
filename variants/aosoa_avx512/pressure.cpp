// aosoa_avx512 pressure (MkPrs): number density from the blocks; P kept in the AoS array and
// in the slot, where the gradient reads it 8 at a time.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {

void pressure(AosoaState& s) {
  const Params& p = s.params;
  store_pressures(s, [&](int i) {
    const double* xi = &s.p.pos[3 * i];
    const double ni = simd::number_density(
        p.re, p.re2, [&](auto&& add) { for_each_block(s, i, xi[0], xi[1], xi[2], add); });
    return pressure_of(ni, p.n0, p.A2, p.density);
  });
}

}  // namespace mps::aosoa_avx512
