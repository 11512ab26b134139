// soa_avx512_float collision (ChkCol): approaching pairs closer than rlim, 16 candidates a step
// in float; new velocities staged in a[] as the textbook does, then committed and mirrored.
#include "variants/common/soa_kernels.hpp"
#include "variants/soa_avx512_float/kernels.hpp"
#include "variants/soa_avx512_float/neighbours.hpp"

namespace mps::soa_avx512_float {

namespace {

template <FloatMode M>
void collision_impl(SoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const float mass = collision_mass(static_cast<float>(p.collision_coefficient),
                                    static_cast<float>(p.density), static_cast<float>(p.density));
  collide_soa_fluid_particles(s, [&](int i) {
    const __m512 rlim2 = _mm512_set1_ps(static_cast<float>(p.rlim2)), cm = _mm512_set1_ps(mass);
    const __m512 ui = _mm512_set1_ps(s.uf[i]), vi = _mm512_set1_ps(s.vf[i]),
                 wi = _mm512_set1_ps(s.wf[i]);
    __m512 dvx = _mm512_setzero_ps(), dvy = dvx, dvz = dvx;
    for_each_block(s, i, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, rlim2);
      if (!m) return;
      simd16::collision_pair(m, b.dx, b.dy, b.dz, b.dist2,
                             _mm512_sub_ps(ui, gather(b, m, s.uf.data())),
                             _mm512_sub_ps(vi, gather(b, m, s.vf.data())),
                             _mm512_sub_ps(wi, gather(b, m, s.wf.data())), cm, dvx, dvy, dvz);
    });
    s.ax[i] = static_cast<R>(s.u[i]) - static_cast<R>(_mm512_reduce_add_ps(dvx));
    s.ay[i] = static_cast<R>(s.v[i]) - static_cast<R>(_mm512_reduce_add_ps(dvy));
    s.az[i] = static_cast<R>(s.w[i]) - static_cast<R>(_mm512_reduce_add_ps(dvz));
  });
}

}  // namespace

MPS_DEFINE_SOA_FLOAT_KERNEL(collision)

}  // namespace mps::soa_avx512_float
