// aosoa_avx512 pressure gradient (PrsGrdTrm): masked minimum, then the repulsive gradient sum,
// pressures loaded a block at a time from the slots (8 doubles, or 16 floats in the float modes).
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {
namespace {

// L: the lanes' element type; R: the precision of per-particle results.
template <class State, class L = typename State::Lane, class R = typename State::Result>
void pressure_gradient_on(State& s) {
  const Params& p = s.params;
  const R inv_density = static_cast<R>(1.0 / p.density), A3 = static_cast<R>(p.A3);
  const L* prs = s.block_prs.data();
  for_each_fluid_particle(s, [&](int i) {
    const double* xi = &s.p.pos[3 * i];
    const auto re = simd::splat(static_cast<L>(p.re)), re2 = simd::splat(static_cast<L>(p.re2));
    auto lowest = simd::splat(static_cast<L>(s.p.prs[i]));
    for_each_block(s, i, xi, [&](const auto& b) {
      const auto m = simd::below(b.live, b.dist2, re2);
      // min(a, b) returns b when a is NaN: P_j first, so a NaN P_j is ignored as in the scalar
      // `if (P_j < Pmin)`.
      lowest = simd::mask_min(lowest, m, simd::load(prs + b.slot), lowest);
    });
    const auto pmin = simd::splat(simd::reduce_min(lowest));
    auto sx = simd::zero_like(re), sy = sx, sz = sx;
    for_each_block(s, i, xi, [&](const auto& b) {
      const auto m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::pressure_gradient_pair(m, b.dx, b.dy, b.dz, b.dist2, re,
                                   simd::sub(simd::load(prs + b.slot), pmin), sx, sy, sz);
    });
    double* a = &s.p.acc[3 * i];
    a[0] = static_cast<R>(simd::reduce_add(sx)) * inv_density * A3;
    a[1] = static_cast<R>(simd::reduce_add(sy)) * inv_density * A3;
    a[2] = static_cast<R>(simd::reduce_add(sz)) * inv_density * A3;
  });
}

}  // namespace

MPS_DEFINE_AOSOA_KERNEL(pressure_gradient)

}  // namespace mps::aosoa_avx512
