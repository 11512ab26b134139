// aosoa_avx512 viscosity (VscTrm): 8 relocated candidates per aligned AVX-512 load.
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/aosoa_avx512/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512 {

void viscosity(AosoaState& s) {
  const Params& p = s.params;
  const double* vel = s.block_vel.data();
  for_each_fluid_particle(s, [&](int i) {
    const double* xi = &s.p.pos[3 * i];
    const double* ui = &s.p.vel[3 * i];
    const __m512d re = _mm512_set1_pd(p.re), re2 = _mm512_set1_pd(p.re2);
    const __m512d u = _mm512_set1_pd(ui[0]), v = _mm512_set1_pd(ui[1]), w = _mm512_set1_pd(ui[2]);
    __m512d sx = _mm512_setzero_pd(), sy = sx, sz = sx;
    for_each_block(s, i, xi[0], xi[1], xi[2], [&](const CandidateBatch& b) {
      const __mmask8 m = simd::below(b.live, b.dist2, re2);
      if (!m) return;
      simd::viscosity_pair(m, b.dist2, re, _mm512_sub_pd(_mm512_load_pd(vel + b.group), u),
                           _mm512_sub_pd(_mm512_load_pd(vel + b.group + 8), v),
                           _mm512_sub_pd(_mm512_load_pd(vel + b.group + 16), w), sx, sy, sz);
    });
    double* a = &s.p.acc[3 * i];
    a[0] = _mm512_reduce_add_pd(sx) * p.A1;
    a[1] = _mm512_reduce_add_pd(sy) * p.A1;
    a[2] = _mm512_reduce_add_pd(sz) * p.A1;
  });
}

}  // namespace mps::aosoa_avx512
