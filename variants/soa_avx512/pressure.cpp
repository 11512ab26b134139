// soa_avx512 pressure (MkPrs): number density over 8 gathered double candidates a step (16
// float ones in the float modes); the equation of state in the state's per-particle precision.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {
namespace {

// L: the lanes' element type; R: the precision of per-particle results.
template <class State, class L = typename State::Lane, class R = typename State::Result>
void pressure_on(State& s) {
  const Params& p = s.params;
  store_soa_pressures(s, [&](int i) {
    const L ni = simd::number_density(static_cast<L>(p.re), static_cast<L>(p.re2),
                                      [&](auto&& add) { for_each_block(s, i, add); });
    return pressure_of(static_cast<R>(ni), static_cast<R>(p.n0), static_cast<R>(p.A2),
                       static_cast<R>(p.density));
  });
}

}  // namespace

MPS_DEFINE_SOA_KERNEL(pressure)

}  // namespace mps::soa_avx512
