// soa_avx512_float pressure (MkPrs): number density over 16 gathered candidates a step in
// float; the equation of state in the mode's per-particle precision; P mirrored for gathers.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512_float/kernels.hpp"
#include "variants/soa_avx512_float/neighbours.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void pressure_impl(SoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  store_soa_pressures(s, [&](int i) {
    const float ni = simd16::number_density(static_cast<float>(p.re), static_cast<float>(p.re2),
                                            [&](auto&& add) { for_each_block(s, i, add); });
    return pressure_of(static_cast<R>(ni), static_cast<R>(p.n0), static_cast<R>(p.A2),
                       static_cast<R>(p.density));
  });
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(pressure)

}  // namespace mps::soa_avx512_float
