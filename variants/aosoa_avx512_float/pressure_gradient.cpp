// aosoa_avx512_float pressure gradient (PrsGrdTrm): masked minimum, then the repulsive
// gradient sum, 16 float lanes, pressures loaded 16 at a time from the slots.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/aosoa_avx512_float/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void pressure_gradient_impl(AosoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const R inv_density = static_cast<R>(1.0 / p.density), A3 = static_cast<R>(p.A3);
  const float* prs = s.block_prs.data();
  for_each_fluid_particle(s, [&](int i) {
    const double* xi = &s.p.pos[3 * i];
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    __m512 lowest = _mm512_set1_ps(static_cast<float>(s.p.prs[i]));
    for_each_block(s, i, xi, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      // P_j first: min returns its second operand for a NaN P_j, which is then ignored.
      lowest = _mm512_mask_min_ps(lowest, m, _mm512_load_ps(prs + b.slot), lowest);
    });
    const __m512 pmin = _mm512_set1_ps(_mm512_reduce_min_ps(lowest));
    __m512 sx = _mm512_setzero_ps(), sy = sx, sz = sx;
    for_each_block(s, i, xi, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      if (!m) return;
      simd16::pressure_gradient_pair(m, b.dx, b.dy, b.dz, b.dist2, re,
                                     _mm512_sub_ps(_mm512_load_ps(prs + b.slot), pmin), sx, sy, sz);
    });
    double* a = &s.p.acc[3 * i];
    a[0] = static_cast<R>(_mm512_reduce_add_ps(sx)) * inv_density * A3;
    a[1] = static_cast<R>(_mm512_reduce_add_ps(sy)) * inv_density * A3;
    a[2] = static_cast<R>(_mm512_reduce_add_ps(sz)) * inv_density * A3;
  });
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(pressure_gradient)

}  // namespace mps::aosoa_avx512_float
