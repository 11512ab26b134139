// soa_avx512 state conversions (baseline code: runs before availability is known).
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

}  // namespace mps
