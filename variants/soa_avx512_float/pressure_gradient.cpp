// soa_avx512_float pressure gradient (PrsGrdTrm): masked minimum, then the repulsive gradient
// sum, 16 gathered candidates a step in float.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512_float/kernels.hpp"
#include "variants/soa_avx512_float/neighbours.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void pressure_gradient_impl(SoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const R inv_density = static_cast<R>(1.0 / p.density), A3 = static_cast<R>(p.A3);
  for_each_soa_fluid_particle(s, [&](int i) {
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    __m512 lowest = _mm512_set1_ps(s.pf[i]);
    for_each_block(s, i, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      // P_j first: min returns its second operand for a NaN P_j, which is then ignored.
      lowest = _mm512_mask_min_ps(lowest, m, gather(b, m, s.pf.data()), lowest);
    });
    const __m512 pmin = _mm512_set1_ps(_mm512_reduce_min_ps(lowest));
    __m512 sx = _mm512_setzero_ps(), sy = sx, sz = sx;
    for_each_block(s, i, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      if (!m) return;
      simd16::pressure_gradient_pair(m, b.dx, b.dy, b.dz, b.dist2, re,
                                     _mm512_sub_ps(gather(b, m, s.pf.data()), pmin), sx, sy, sz);
    });
    s.ax[i] = static_cast<R>(_mm512_reduce_add_ps(sx)) * inv_density * A3;
    s.ay[i] = static_cast<R>(_mm512_reduce_add_ps(sy)) * inv_density * A3;
    s.az[i] = static_cast<R>(_mm512_reduce_add_ps(sz)) * inv_density * A3;
  });
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(pressure_gradient)

}  // namespace mps::soa_avx512_float
