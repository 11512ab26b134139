// aosoa_avx512 pressure (MkPrs): number density from the blocks (8 doubles, or 16 floats in the
// float modes); the equation of state in the state's per-particle precision; P kept in the AoS
// array and in the slot, where the gradient reads it a block at a time.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {
namespace {

// L: the lanes' element type; R: the precision of per-particle results.
template <class State, class L = typename State::Lane, class R = typename State::Result>
void pressure_on(State& s) {
  const Params& p = s.params;
  store_pressures(s, [&](int i) {
    const L ni = simd::number_density(static_cast<L>(p.re), static_cast<L>(p.re2), [&](auto&& add) {
      for_each_block(s, i, &s.p.pos[3 * i], add);
    });
    return pressure_of(static_cast<R>(ni), static_cast<R>(p.n0), static_cast<R>(p.A2),
                       static_cast<R>(p.density));
  });
}

}  // namespace

MPS_DEFINE_AOSOA_KERNEL(pressure)

}  // namespace mps::aosoa_avx512
