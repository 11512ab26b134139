// What the SoA states (the soa_avx512 family) hold whatever their lane count: one double
// array per component (x[], y[], z[], u[], ...), the types, a cell list and the AoS view of them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

struct SoaArrays {
  Params params;
  std::vector<double> x, y, z, u, v, w, ax, ay, az, p;
  std::vector<int> type;
  // Cell list: the particles of bucket b are bucket_particles[bucket_start[b] ..
  // bucket_start[b + 1]), in increasing id, so the 3 buckets along x of one (y, z) row are
  // one contiguous range.
  std::vector<int> bucket_start, bucket_particles, bucket_fill;
  ParticleSet cache;

  explicit SoaArrays(const Params& prm) : params(prm) {}
  // The AoS arrays, gathered into cache.
  const ParticleSet& canonical() {
    const std::size_t n = size();
    cache.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cache.pos[3 * i] = x[i], cache.pos[3 * i + 1] = y[i], cache.pos[3 * i + 2] = z[i];
      cache.vel[3 * i] = u[i], cache.vel[3 * i + 1] = v[i], cache.vel[3 * i + 2] = w[i];
      cache.acc[3 * i] = ax[i], cache.acc[3 * i + 1] = ay[i], cache.acc[3 * i + 2] = az[i];
      cache.prs[i] = p[i];
    }
    cache.type = type;
    return cache;
  }
  std::size_t size() const { return type.size(); }
  std::size_t ghost_count() const {
    return static_cast<std::size_t>(std::count(type.begin(), type.end(), kGhost));
  }
  ParticleView view(std::size_t i) const { return {type[i], x[i], y[i], z[i], u[i], v[i], w[i]}; }
  std::vector<std::pair<std::string, double>> counters() const { return {}; }
};

}  // namespace mps
