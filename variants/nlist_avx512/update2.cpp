// nlist_avx512 correction (UpPcl2): u += a dt; x += a dt^2; a = 0; out-of-domain check. The
// lists' check rides along: each fluid particle's distance from where its list was built.
#include <algorithm>

#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/list_walk.hpp"
#include "variants/nlist_avx512/moves.hpp"

namespace mps::nlist_avx512 {

void update2(NlistState& s) {
  const double dt = s.params.dt;
  const int n = s.live;
  const int first = s.walls();  // walls never move: sorted first
  s.moved_by.resize(n);
  double worst = 0.0;  // ensure_list's measure, the same bits (it reads only the fluid's)
#pragma omp parallel reduction(max : worst)
  {
    __m512d farthest = _mm512_setzero_pd();
    // 8 particles at a time, the scalar correction's operations lane by lane (the same bits):
    // u += a dt; x += (a dt) dt; a = 0; then the distance from the list's position. Each
    // thread its share of the particles (an equal part unless the affinity schedule applies).
    const auto [lo, hi] = my_part(s, first, n, 8, omp_get_thread_num(), omp_get_num_threads());
    for (int k = lo; k < hi; k += 8) {
      const __mmask16 m16 = simd::tail_mask(hi - k);
      const __mmask8 fluid = static_cast<__mmask8>(_mm512_mask_cmpeq_epi32_mask(
          m16, _mm512_maskz_loadu_epi32(m16, s.type.data() + k), _mm512_set1_epi32(kFluid)));
      if (!fluid) continue;
      const __m512d step = _mm512_set1_pd(dt), zero = _mm512_setzero_pd();
      double* const velocity[3] = {s.u.data() + k, s.v.data() + k, s.w.data() + k};
      double* const position[3] = {s.x.data() + k, s.y.data() + k, s.z.data() + k};
      double* const acceleration[3] = {s.ax.data() + k, s.ay.data() + k, s.az.data() + k};
      const double* const listed_at[3] = {s.x0.data() + k, s.y0.data() + k, s.z0.data() + k};
      __m512d moved[3], dist2 = zero;
      for (int a = 0; a < 3; ++a) {
        const __m512d gained = _mm512_mul_pd(_mm512_maskz_loadu_pd(fluid, acceleration[a]), step);
        _mm512_mask_storeu_pd(velocity[a], fluid,
                              _mm512_add_pd(_mm512_maskz_loadu_pd(fluid, velocity[a]), gained));
        moved[a] =
            _mm512_add_pd(_mm512_maskz_loadu_pd(fluid, position[a]), _mm512_mul_pd(gained, step));
        _mm512_mask_storeu_pd(position[a], fluid, moved[a]);
        _mm512_mask_storeu_pd(acceleration[a], fluid, zero);
        const __m512d d = _mm512_sub_pd(moved[a], _mm512_maskz_loadu_pd(fluid, listed_at[a]));
        dist2 =
            _mm512_add_pd(dist2, _mm512_mul_pd(d, d));  // (dx dx + dy dy) + dz dz, as the scalar
      }
      const __mmask8 leaving = outside_domain_lanes(s.params, fluid, moved[0], moved[1], moved[2]);
      const __mmask8 staying = static_cast<__mmask8>(fluid & ~leaving);
      const __m512d distance = _mm512_sqrt_pd(dist2);
      _mm512_mask_storeu_pd(s.moved_by.data() + k, staying, distance);
      farthest = _mm512_mask_max_pd(farthest, staying, distance,
                                    farthest);  // a NaN is skipped, as by std::max
      for (__mmask8 l = leaving; l; l &= static_cast<__mmask8>(l - 1))
        leave(s, k + __builtin_ctz(l));
    }
    alignas(64) double lane[8];
    _mm512_store_pd(lane, farthest);
    for (double d : lane) worst = std::max(worst, d);
  }
  s.worst_move = worst;
  s.phase.moved_by_update2();
  s.fluid_density_ready = false;
}

}  // namespace mps::nlist_avx512
