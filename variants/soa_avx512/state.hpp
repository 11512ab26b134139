// soa_avx512 state: one array per component (x[], y[], z[], u[], ...) and a cell list.
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"
#include "variants/common/fault.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

struct SoaState {
  Params params;
  std::vector<double> x, y, z, u, v, w, ax, ay, az, p;
  std::vector<int> type;
  // Cell list: the particles of bucket b are bucket_particles[bucket_start[b] ..
  // bucket_start[b + 1]), in increasing id, so the 3 buckets along x of one (y, z) row are
  // one contiguous range.
  std::vector<int> bucket_start, bucket_particles, bucket_fill;
  ParticleSet cache;
  unsigned char lane_mask;  // 0xFF; see variants/common/fault.hpp

  SoaState(const Params& prm, const SolverOptions&) : params(prm), lane_mask(simd_lane_mask()) {}
  void load(const ParticleSet& s);
  const ParticleSet& canonical();
  std::size_t size() const { return type.size(); }
  std::size_t ghost_count() const;
  ParticleView view(std::size_t i) const { return {type[i], x[i], y[i], z[i], u[i], v[i], w[i]}; }
  std::vector<std::pair<std::string, double>> counters() const { return {}; }
};

}  // namespace mps
