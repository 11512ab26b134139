// soa_avx512 pressure gradient (PrsGrdTrm): Pmin over the neighbours, then the gradient sum,
// 8 gathered double candidates a step (16 float ones in the float modes).
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {
namespace {

// L: the lanes' element type; R: the precision of per-particle results.
template <class State, class L = typename State::Lane, class R = typename State::Result>
void pressure_gradient_on(State& s) {
  const Params& p = s.params;
  const R inv_density = static_cast<R>(1.0 / p.density), A3 = static_cast<R>(p.A3);
  for_each_soa_fluid_particle(s, [&](int i) {
    const auto re = simd::splat(static_cast<L>(p.re)), re2 = simd::splat(static_cast<L>(p.re2));
    auto lowest = simd::splat(s.lane_p()[i]);
    for_each_block(s, i, [&](const auto& b) {
      const auto m = simd::below(b.live, b.dist2, re2);
      // min(a, b) returns b when a is NaN: P_j first, so a NaN P_j is ignored as in the scalar
      // `if (P_j < Pmin)`.
      lowest = simd::mask_min(lowest, m, gather(b, m, s.lane_p()), lowest);
    });
    const auto pmin = simd::splat(simd::reduce_min(lowest));
    auto sx = simd::zero_like(re), sy = sx, sz = sx;
    for_each_block(s, i, [&](const auto& b) {
      const auto m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::pressure_gradient_pair(m, b.dx, b.dy, b.dz, b.dist2, re,
                                   simd::sub(gather(b, m, s.lane_p()), pmin), sx, sy, sz);
    });
    s.ax[i] = static_cast<R>(simd::reduce_add(sx)) * inv_density * A3;
    s.ay[i] = static_cast<R>(simd::reduce_add(sy)) * inv_density * A3;
    s.az[i] = static_cast<R>(simd::reduce_add(sz)) * inv_density * A3;
  });
}

}  // namespace

MPS_DEFINE_SOA_KERNEL(pressure_gradient)

}  // namespace mps::soa_avx512
