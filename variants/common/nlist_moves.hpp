// The list variants' scalar per-particle moves (nlist_avx512, nlist_hwy): leaving the domain as
// a ghost, and each particle's distance from where its list was built. Plain C++ with internal
// linkage, so each translation unit, whatever its instruction set, has its own copy.
#pragma once

#include <algorithm>
#include <cmath>

#include "kernels/parallel_region.hpp"
#include "kernels/particles.hpp"
#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_moves {
namespace {

// On leaving the domain: a ghost at rest, its position kept in left_at, its coordinates far
// away for the neighbour loops.
inline void leave(NlistState& s, int k) {
  s.type[k] = kGhost;
  s.left_at[s.id[k]] = {s.x[k], s.y[k], s.z[k]};
  s.x[k] = s.y[k] = s.z[k] = NlistState::kFarAway;
  s.p[k] = s.u[k] = s.v[k] = s.w[k] = 0.0;
}

// How far fluid particle k is from where its list was built.
inline double moved_since_list(const NlistState& s, int k) {
  const double dx = s.x[k] - s.x0[k], dy = s.y[k] - s.y0[k], dz = s.z[k] - s.z0[k];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// Every live particle's distance from where its list was built into moved_by; returns the
// largest (when update2 has not measured them as it moved the fluid).
inline double largest_move(NlistState& s) {
  const int live = s.live;
  s.moved_by.resize(live);
  double worst = 0.0;
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (int k = 0; k < live; ++k) {
      // Walls do not move; ghosts are far away on purpose and have no list.
      const double d = s.type[k] == kFluid ? moved_since_list(s, k) : 0.0;
      s.moved_by[k] = d;
      worst = std::max(worst, d);
    }
  }
  return worst;
}

}  // namespace
}  // namespace mps::nlist_moves
