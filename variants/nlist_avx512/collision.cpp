// nlist_avx512 collision (ChkCol): approaching listed pairs closer than rlim; new velocities
// staged in a[] as the textbook does, then committed.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/neighbours.hpp"

namespace mps::nlist_avx512 {

void collision(NlistState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const int n = s.live;
  const double mass = collision_mass(p.collision_coefficient, p.density, p.density);
#pragma omp parallel
  {
#pragma omp for schedule(runtime)
    for (int k = 0; k < n; ++k) {
      if (s.type[k] != kFluid) continue;
      const __m512d rlim2 = _mm512_set1_pd(p.rlim2), cm = _mm512_set1_pd(mass);
      const __m512d ui = _mm512_set1_pd(s.u[k]), vi = _mm512_set1_pd(s.v[k]), wi = _mm512_set1_pd(s.w[k]);
      __m512d dvx = _mm512_setzero_pd(), dvy = dvx, dvz = dvx;
      for_each_listed(s, k, [&](const Block& b) {
        const __mmask8 m = simd::below(b.live, b.dist2, rlim2);
        if (!m) return;
        simd::collision_pair(m, b.dx, b.dy, b.dz, b.dist2, _mm512_sub_pd(ui, gather(b, m, s.u.data())),
                             _mm512_sub_pd(vi, gather(b, m, s.v.data())),
                             _mm512_sub_pd(wi, gather(b, m, s.w.data())), cm, dvx, dvy, dvz);
      });
      s.ax[k] = s.u[k] - _mm512_reduce_add_pd(dvx);
      s.ay[k] = s.v[k] - _mm512_reduce_add_pd(dvy);
      s.az[k] = s.w[k] - _mm512_reduce_add_pd(dvz);
    }
#pragma omp for schedule(static)
    for (int k = 0; k < n; ++k)
      if (s.type[k] == kFluid) s.u[k] = s.ax[k], s.v[k] = s.ay[k], s.w[k] = s.az[k];
  }
}

}  // namespace mps::nlist_avx512
