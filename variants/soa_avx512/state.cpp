// soa_avx512 state conversions, double and float (baseline code: runs before availability is
// known).
#include "variants/soa_avx512/state.hpp"

namespace mps {

void SoaState::load(const ParticleSet& s) {
  const std::size_t n = s.size();
  for (auto* a : {&x, &y, &z, &u, &v, &w, &ax, &ay, &az, &p}) a->assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = s.pos[3 * i], y[i] = s.pos[3 * i + 1], z[i] = s.pos[3 * i + 2];
    u[i] = s.vel[3 * i], v[i] = s.vel[3 * i + 1], w[i] = s.vel[3 * i + 2];
    ax[i] = s.acc[3 * i], ay[i] = s.acc[3 * i + 1], az[i] = s.acc[3 * i + 2];
    p[i] = s.prs[i];
  }
  type = s.type;
  bucket_start.assign(params.buckets + 1, 0);
  bucket_particles.assign(n, -1);
  bucket_fill.assign(params.buckets, 0);
}

template <FloatMode M>
void SoaFloatState<M>::load(const ParticleSet& s) {
  const std::size_t n = s.size();
  for (auto* a : {&x, &y, &z, &u, &v, &w, &ax, &ay, &az, &p}) a->assign(n, 0.0);
  for (auto* a : {&xf, &yf, &zf, &uf, &vf, &wf, &pf}) a->assign(n, 0.0f);
  // fp32 stores the state in float from the start: round everything once.
  auto stored = [](double value) {
    return M == FloatMode::fp32 ? static_cast<double>(static_cast<float>(value)) : value;
  };
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = stored(s.pos[3 * i]), y[i] = stored(s.pos[3 * i + 1]), z[i] = stored(s.pos[3 * i + 2]);
    u[i] = stored(s.vel[3 * i]), v[i] = stored(s.vel[3 * i + 1]), w[i] = stored(s.vel[3 * i + 2]);
    ax[i] = stored(s.acc[3 * i]), ay[i] = stored(s.acc[3 * i + 1]),
    az[i] = stored(s.acc[3 * i + 2]);
    p[i] = stored(s.prs[i]);
    pf[i] = static_cast<float>(p[i]);
    mirror(i);
  }
  type = s.type;
  bucket_start.assign(params.buckets + 1, 0);
  bucket_particles.assign(n, -1);
  bucket_fill.assign(params.buckets, 0);
}

template struct SoaFloatState<FloatMode::fp32>;
template struct SoaFloatState<FloatMode::mixed>;

}  // namespace mps
