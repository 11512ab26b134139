// aosoa_avx512_float collision (ChkCol): approaching pairs closer than rlim, 16 lanes in float;
// new velocities staged in acc as the textbook does, committed to the AoS arrays and the slots.
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/aosoa_avx512_float/neighbours.hpp"
#include "variants/common/aosoa_kernels.hpp"

namespace mps::aosoa_avx512_float {

namespace {

template <FloatMode M>
void collision_impl(AosoaFloatState<M>& s) {
  using R = Real<M>;
  const Params& p = s.params;
  const float mass = collision_mass(static_cast<float>(p.collision_coefficient),
                                    static_cast<float>(p.density), static_cast<float>(p.density));
  const float* vel = s.block_vel.data();
  collide_fluid_particles(s, [&](int i, const double* xi, const double* ui) {
    const __m512 rlim2 = _mm512_set1_ps(static_cast<float>(p.rlim2)), cm = _mm512_set1_ps(mass);
    const __m512 u = _mm512_set1_ps(static_cast<float>(ui[0])),
                 v = _mm512_set1_ps(static_cast<float>(ui[1])),
                 w = _mm512_set1_ps(static_cast<float>(ui[2]));
    __m512 dvx = _mm512_setzero_ps(), dvy = dvx, dvz = dvx;
    for_each_block(s, i, xi, [&](const CandidateBatch& b) {
      const __mmask16 m = simd16::below(b.live, b.dist2, rlim2);
      if (!m) return;
      simd16::collision_pair(
          m, b.dx, b.dy, b.dz, b.dist2, _mm512_sub_ps(u, _mm512_load_ps(vel + b.group)),
          _mm512_sub_ps(v, _mm512_load_ps(vel + b.group + 16)),
          _mm512_sub_ps(w, _mm512_load_ps(vel + b.group + 32)), cm, dvx, dvy, dvz);
    });
    double* a = &s.p.acc[3 * i];
    a[0] = static_cast<R>(ui[0]) - static_cast<R>(_mm512_reduce_add_ps(dvx));
    a[1] = static_cast<R>(ui[1]) - static_cast<R>(_mm512_reduce_add_ps(dvy));
    a[2] = static_cast<R>(ui[2]) - static_cast<R>(_mm512_reduce_add_ps(dvz));
  });
}

}  // namespace

MPS_DEFINE_FLOAT_KERNEL(collision)

}  // namespace mps::aosoa_avx512_float
