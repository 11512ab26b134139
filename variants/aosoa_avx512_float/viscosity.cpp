// aosoa_avx512_float viscosity (VscTrm): 16 relocated candidates per aligned float load.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/aosoa_avx512_float/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void viscosity_impl(AosoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const float* vel = s.block_vel.data();
  for_each_fluid_particle(s, [&](int i) {
    const double* xi = &s.p.pos[3 * i];
    const double* ui = &s.p.vel[3 * i];
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    const __m512 u = _mm512_set1_ps(static_cast<float>(ui[0])),
                 v = _mm512_set1_ps(static_cast<float>(ui[1])),
                 w = _mm512_set1_ps(static_cast<float>(ui[2]));
    __m512 sx = _mm512_setzero_ps(), sy = sx, sz = sx;
    for_each_block(s, i, xi, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      if (!m) return;
      simd16::viscosity_pair(m, b.dist2, re, _mm512_sub_ps(_mm512_load_ps(vel + b.group), u),
                             _mm512_sub_ps(_mm512_load_ps(vel + b.group + 16), v),
                             _mm512_sub_ps(_mm512_load_ps(vel + b.group + 32), w), sx, sy, sz);
    });
    double* a = &s.p.acc[3 * i];
    const R A1 = static_cast<R>(p.A1);
    a[0] = static_cast<R>(_mm512_reduce_add_ps(sx)) * A1;
    a[1] = static_cast<R>(_mm512_reduce_add_ps(sy)) * A1;
    a[2] = static_cast<R>(_mm512_reduce_add_ps(sz)) * A1;
  });
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(viscosity)

}  // namespace mps::aosoa_avx512_float
