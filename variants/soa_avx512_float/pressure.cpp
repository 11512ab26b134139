// soa_avx512_float pressure (MkPrs): number density over 16 gathered candidates a step in
// float; the equation of state in the mode's per-particle precision; P mirrored for gathers.
#include "kernels/dry_walls.hpp"
#include "variants/soa_avx512_float/kernels.hpp"
#include "variants/soa_avx512_float/neighbours.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void pressure_impl(SoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const auto wet =
      wet_buckets_if_skipping(p, n, s.type.data(), s.x.data(), s.y.data(), s.z.data(), 1);
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.type[i] == kGhost) continue;
    if (dry_wall(p, wet, s.type[i], s.x[i], s.y[i], s.z[i])) {
      s.p[i] = s.pf[i] = 0.0f;
      continue;
    }
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    __m512 ni = _mm512_setzero_ps();
    for_each_block(s, i, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      ni = _mm512_mask_add_ps(ni, m, ni, simd16::weight(m, b.dist2, re));
    });
    s.p[i] = pressure_of(static_cast<R>(_mm512_reduce_add_ps(ni)), static_cast<R>(p.n0),
                         static_cast<R>(p.A2), static_cast<R>(p.density));
    s.pf[i] = static_cast<float>(s.p[i]);
  }
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(pressure)

}  // namespace mps::soa_avx512_float
