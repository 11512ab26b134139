// aosoa_avx512_float pressure (MkPrs): number density summed over 16 float lanes; the
// equation of state in the mode's per-particle precision; P kept in the AoS array and the slot.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/aosoa_avx512_float/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void pressure_impl(AosoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  store_pressures(s, [&](int i) {
    const float ni =
        simd16::number_density(static_cast<float>(p.re), static_cast<float>(p.re2),
                               [&](auto&& add) { for_each_block(s, i, &s.p.pos[3 * i], add); });
    return pressure_of(static_cast<R>(ni), static_cast<R>(p.n0), static_cast<R>(p.A2),
                       static_cast<R>(p.density));
  });
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(pressure)

}  // namespace mps::aosoa_avx512_float
