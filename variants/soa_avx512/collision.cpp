// soa_avx512 collision (ChkCol): approaching pairs closer than rlim, 8 candidates a step; new
// velocities staged in a[] as the textbook does, then committed.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512/kernels.hpp"
#include "variants/soa_avx512/neighbours.hpp"

namespace mps::soa_avx512 {

void collision(SoaState& s) {
  const Params& p = s.params;
  const double mass = collision_mass(p.collision_coefficient, p.density, p.density);
  collide_soa_fluid_particles(s, [&](int i) {
    const __m512d rlim2 = _mm512_set1_pd(p.rlim2), cm = _mm512_set1_pd(mass);
    const __m512d ui = _mm512_set1_pd(s.u[i]), vi = _mm512_set1_pd(s.v[i]),
                  wi = _mm512_set1_pd(s.w[i]);
    __m512d dvx = _mm512_setzero_pd(), dvy = dvx, dvz = dvx;
    for_each_block(s, i, s.x[i], s.y[i], s.z[i], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, rlim2);
      if (!m) return;
      simd::collision_pair(m, b.dx, b.dy, b.dz, b.dist2,
                           _mm512_sub_pd(ui, gather(b, m, s.u.data())),
                           _mm512_sub_pd(vi, gather(b, m, s.v.data())),
                           _mm512_sub_pd(wi, gather(b, m, s.w.data())), cm, dvx, dvy, dvz);
    });
    s.ax[i] = s.u[i] - _mm512_reduce_add_pd(dvx);
    s.ay[i] = s.v[i] - _mm512_reduce_add_pd(dvy);
    s.az[i] = s.w[i] - _mm512_reduce_add_pd(dvz);
  });
}

}  // namespace mps::soa_avx512
