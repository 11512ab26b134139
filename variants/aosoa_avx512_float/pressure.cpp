// aosoa_avx512_float pressure (MkPrs): number density summed over 16 float lanes; the
// equation of state in the mode's per-particle precision; P kept in the AoS array and the slot.
#include "kernels/dry_walls.hpp"
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/aosoa_avx512_float/neighbours.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void pressure_impl(AosoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const double* x = s.p.pos.data();
  const auto wet = wet_buckets_if_skipping(p, n, s.p.type.data(), x, x + 1, x + 2, 3);
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) continue;
    if (dry_wall(p, wet, s.p.type[i], x[3 * i], x[3 * i + 1], x[3 * i + 2])) {
      s.p.prs[i] = s.block_prs[s.slot_of[i]] = 0.0f;
      continue;
    }
    const __m512 re = _mm512_set1_ps(static_cast<float>(p.re)),
                 re2 = _mm512_set1_ps(static_cast<float>(p.re2));
    __m512 ni = _mm512_setzero_ps();
    for_each_block(s, i, &s.p.pos[3 * i], [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, re2);
      ni = _mm512_mask_add_ps(ni, m, ni, simd16::weight(m, b.dist2, re));
    });
    s.p.prs[i] = pressure_of(static_cast<R>(_mm512_reduce_add_ps(ni)), static_cast<R>(p.n0),
                             static_cast<R>(p.A2), static_cast<R>(p.density));
    s.block_prs[s.slot_of[i]] = static_cast<float>(s.p.prs[i]);
  }
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(pressure)

}  // namespace mps::aosoa_avx512_float
