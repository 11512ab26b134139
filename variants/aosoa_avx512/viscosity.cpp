// aosoa_avx512 viscosity (VscTrm): 8 relocated double candidates per aligned AVX-512 load, or
// 16 float ones in the float modes (the sum scaled in the mode's per-particle precision).
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {
namespace {

// L: the lanes' element type; R: the precision of per-particle results.
template <class State, class L = typename State::Lane, class R = typename State::Result>
void viscosity_on(State& s) {
  constexpr int kLanes = State::kLanes;
  const Params& p = s.params;
  const L* vel = s.block_vel.data();
  for_each_fluid_particle(s, [&](int i) {
    const double* xi = &s.p.pos[3 * i];
    const double* ui = &s.p.vel[3 * i];
    const auto re = simd::splat(static_cast<L>(p.re)), re2 = simd::splat(static_cast<L>(p.re2));
    const auto u = simd::splat(static_cast<L>(ui[0])), v = simd::splat(static_cast<L>(ui[1])),
               w = simd::splat(static_cast<L>(ui[2]));
    auto sx = simd::zero_like(re), sy = sx, sz = sx;
    for_each_block(s, i, xi, [&](const auto& b) {
      const auto m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::viscosity_pair(m, b.dist2, re, simd::sub(simd::load(vel + b.group), u),
                           simd::sub(simd::load(vel + b.group + kLanes), v),
                           simd::sub(simd::load(vel + b.group + 2 * kLanes), w), sx, sy, sz);
    });
    double* a = &s.p.acc[3 * i];
    const R A1 = static_cast<R>(p.A1);
    a[0] = static_cast<R>(simd::reduce_add(sx)) * A1;
    a[1] = static_cast<R>(simd::reduce_add(sy)) * A1;
    a[2] = static_cast<R>(simd::reduce_add(sz)) * A1;
  });
}

}  // namespace

MPS_DEFINE_AOSOA_KERNEL(viscosity)

}  // namespace mps::aosoa_avx512
