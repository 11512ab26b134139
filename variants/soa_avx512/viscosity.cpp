// soa_avx512 viscosity (VscTrm): 8 gathered double candidates a step, or 16 float ones in the
// float modes (their mirrors gathered; the sum scaled in the mode's per-particle precision).
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {
namespace {

// L: the lanes' element type; R: the precision of per-particle results.
template <class State, class L = typename State::Lane, class R = typename State::Result>
void viscosity_on(State& s) {
  const Params& p = s.params;
  const R A1 = static_cast<R>(p.A1);
  for_each_soa_fluid_particle(s, [&](int i) {
    const auto re = simd::splat(static_cast<L>(p.re)), re2 = simd::splat(static_cast<L>(p.re2));
    const auto ui = simd::splat(s.lane_u()[i]), vi = simd::splat(s.lane_v()[i]),
               wi = simd::splat(s.lane_w()[i]);
    auto sx = simd::zero_like(re), sy = sx, sz = sx;
    for_each_block(s, i, [&](const auto& b) {
      const auto m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::viscosity_pair(m, b.dist2, re, simd::sub(gather(b, m, s.lane_u()), ui),
                           simd::sub(gather(b, m, s.lane_v()), vi),
                           simd::sub(gather(b, m, s.lane_w()), wi), sx, sy, sz);
    });
    s.ax[i] = static_cast<R>(simd::reduce_add(sx)) * A1;
    s.ay[i] = static_cast<R>(simd::reduce_add(sy)) * A1;
    s.az[i] = static_cast<R>(simd::reduce_add(sz)) * A1;
  });
}

}  // namespace

MPS_DEFINE_SOA_KERNEL(viscosity)

}  // namespace mps::soa_avx512
