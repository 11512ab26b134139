// aosoa_avx512 collision (ChkCol): approaching pairs closer than rlim from the blocks; new
// velocities staged in acc as the textbook does, committed to the AoS arrays and the slots.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {

void collision(AosoaState& s) {
  const Params& p = s.params;
  const double mass = collision_mass(p.collision_coefficient, p.density, p.density);
  const double* vel = s.block_vel.data();
  collide_fluid_particles(s, [&](int i, const double* xi, const double* ui) {
    const __m512d rlim2 = _mm512_set1_pd(p.rlim2), cm = _mm512_set1_pd(mass);
    const __m512d u = _mm512_set1_pd(ui[0]), v = _mm512_set1_pd(ui[1]), w = _mm512_set1_pd(ui[2]);
    __m512d dvx = _mm512_setzero_pd(), dvy = dvx, dvz = dvx;
    for_each_block(s, i, xi[0], xi[1], xi[2], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, rlim2);
      if (!m) return;
      simd::collision_pair(m, b.dx, b.dy, b.dz, b.dist2,
                           _mm512_sub_pd(u, _mm512_load_pd(vel + b.group)),
                           _mm512_sub_pd(v, _mm512_load_pd(vel + b.group + 8)),
                           _mm512_sub_pd(w, _mm512_load_pd(vel + b.group + 16)), cm, dvx, dvy, dvz);
    });
    double* a = &s.p.acc[3 * i];
    a[0] = ui[0] - _mm512_reduce_add_pd(dvx);
    a[1] = ui[1] - _mm512_reduce_add_pd(dvy);
    a[2] = ui[2] - _mm512_reduce_add_pd(dvz);
  });
}

}  // namespace mps::aosoa_avx512
