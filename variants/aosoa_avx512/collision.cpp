// aosoa_avx512 collision (ChkCol): approaching pairs closer than rlim from the blocks (8
// doubles, or 16 floats in the float modes); new velocities staged in acc as the textbook does,
// committed to the AoS arrays and the slots.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {
namespace {

// L: the lanes' element type; R: the precision of per-particle results.
template <class State, class L = typename State::Lane, class R = typename State::Result>
void collision_on(State& s) {
  constexpr int kLanes = State::kLanes;
  const Params& p = s.params;
  const L mass = collision_mass(static_cast<L>(p.collision_coefficient), static_cast<L>(p.density),
                                static_cast<L>(p.density));
  const L* vel = s.block_vel.data();
  collide_fluid_particles(s, [&](int i, const double* xi, const double* ui) {
    const auto rlim2 = simd::splat(static_cast<L>(p.rlim2)), cm = simd::splat(mass);
    const auto u = simd::splat(static_cast<L>(ui[0])), v = simd::splat(static_cast<L>(ui[1])),
               w = simd::splat(static_cast<L>(ui[2]));
    auto dvx = simd::zero_like(cm), dvy = dvx, dvz = dvx;
    for_each_block(s, i, xi, [&](const auto& b) {
      const auto m = simd::below(b.live, b.dist2, rlim2);
      if (!m) return;
      simd::collision_pair(m, b.dx, b.dy, b.dz, b.dist2, simd::sub(u, simd::load(vel + b.group)),
                           simd::sub(v, simd::load(vel + b.group + kLanes)),
                           simd::sub(w, simd::load(vel + b.group + 2 * kLanes)), cm, dvx, dvy, dvz);
    });
    double* a = &s.p.acc[3 * i];
    a[0] = static_cast<R>(ui[0]) - static_cast<R>(simd::reduce_add(dvx));
    a[1] = static_cast<R>(ui[1]) - static_cast<R>(simd::reduce_add(dvy));
    a[2] = static_cast<R>(ui[2]) - static_cast<R>(simd::reduce_add(dvz));
  });
}

}  // namespace

MPS_DEFINE_AOSOA_KERNEL(collision)

}  // namespace mps::aosoa_avx512
