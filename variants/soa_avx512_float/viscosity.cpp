// soa_avx512_float viscosity (VscTrm): 16 gathered candidates per AVX-512 step, in float.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512_float/kernels.hpp"
#include "variants/soa_avx512_float/neighbours.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void viscosity_impl(SoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const R A1 = static_cast<R>(p.A1);
  for_each_soa_fluid_particle(s, [&](int i) {
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    const __m512 ui = _mm512_set1_ps(s.uf[i]), vi = _mm512_set1_ps(s.vf[i]),
                 wi = _mm512_set1_ps(s.wf[i]);
    __m512 sx = _mm512_setzero_ps(), sy = sx, sz = sx;
    for_each_block(s, i, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      if (!m) return;
      simd16::viscosity_pair(m, b.dist2, re, _mm512_sub_ps(gather(b, m, s.uf.data()), ui),
                             _mm512_sub_ps(gather(b, m, s.vf.data()), vi),
                             _mm512_sub_ps(gather(b, m, s.wf.data()), wi), sx, sy, sz);
    });
    s.ax[i] = static_cast<R>(_mm512_reduce_add_ps(sx)) * A1;
    s.ay[i] = static_cast<R>(_mm512_reduce_add_ps(sy)) * A1;
    s.az[i] = static_cast<R>(_mm512_reduce_add_ps(sz)) * A1;
  });
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(viscosity)

}  // namespace mps::soa_avx512_float
