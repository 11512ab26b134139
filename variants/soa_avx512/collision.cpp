// soa_avx512 collision (ChkCol): approaching pairs closer than rlim, 8 double candidates a step
// (16 float ones in the float modes); new velocities staged in a[] as the textbook does, then
// committed (and mirrored).
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {
namespace {

// L: the lanes' element type; R: the precision of per-particle results.
template <class State, class L = typename State::Lane, class R = typename State::Result>
void collision_on(State& s) {
  const Params& p = s.params;
  const L mass = collision_mass(static_cast<L>(p.collision_coefficient), static_cast<L>(p.density),
                                static_cast<L>(p.density));
  collide_soa_fluid_particles(s, [&](int i) {
    const auto rlim2 = simd::splat(static_cast<L>(p.rlim2)), cm = simd::splat(mass);
    const auto ui = simd::splat(s.lane_u()[i]), vi = simd::splat(s.lane_v()[i]),
               wi = simd::splat(s.lane_w()[i]);
    auto dvx = simd::zero_like(cm), dvy = dvx, dvz = dvx;
    for_each_block(s, i, [&](const auto& b) {
      const auto m = simd::below(b.live, b.dist2, rlim2);
      if (!m) return;
      simd::collision_pair(m, b.dx, b.dy, b.dz, b.dist2, simd::sub(ui, gather(b, m, s.lane_u())),
                           simd::sub(vi, gather(b, m, s.lane_v())),
                           simd::sub(wi, gather(b, m, s.lane_w())), cm, dvx, dvy, dvz);
    });
    s.ax[i] = static_cast<R>(s.u[i]) - static_cast<R>(simd::reduce_add(dvx));
    s.ay[i] = static_cast<R>(s.v[i]) - static_cast<R>(simd::reduce_add(dvy));
    s.az[i] = static_cast<R>(s.w[i]) - static_cast<R>(simd::reduce_add(dvz));
  });
}

}  // namespace

MPS_DEFINE_SOA_KERNEL(collision)

}  // namespace mps::soa_avx512
