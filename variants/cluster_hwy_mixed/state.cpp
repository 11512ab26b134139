// cluster_hwy_mixed state: the float copies written from the double state (baseline code, in the
// walk's own timed kernel).
#include <algorithm>

#include "variants/cluster_hwy_mixed/kernels.hpp"

namespace mps::cluster_hwy_mixed {

void write_floats(ClusterHwyMixedState& s, Floats also) {
  const int n = static_cast<int>(s.size()), live = s.live;
  const std::size_t floats = static_cast<std::size_t>(n) + 8;
  if (s.fx.size() != floats) {
    for (auto* a : {&s.fx, &s.fy, &s.fz, &s.fu, &s.fv, &s.fw, &s.fp, &s.fmin})
      a->assign(floats, 0.0f);
    s.floats_built = -1;
  }
  const bool reordered = s.floats_built != s.list_builds;
  const bool positions = reordered || !s.float_positions;
  const double* o = s.params.domain_min.data();
  float *const fx = s.fx.data(), *const fy = s.fy.data(), *const fz = s.fz.data();
  float *const fu = s.fu.data(), *const fv = s.fv.data(), *const fw = s.fw.data();
  float* const fp = s.fp.data();
  // A ghost's coordinates (kFarAway) would be inf in float, and inf times a zeroed term NaN:
  // they stay far away, but finite.
  const auto coordinate = [](double c) { return static_cast<float>(std::min(c, 1e30)); };
  const auto write = [&](int k, bool xyz, bool uvw) {
    if (xyz)
      fx[k] = coordinate(s.x[k] - o[0]), fy[k] = coordinate(s.y[k] - o[1]),
      fz[k] = coordinate(s.z[k] - o[2]);
    if (uvw) {
      fu[k] = static_cast<float>(s.u[k]), fv[k] = static_cast<float>(s.v[k]);
      fw[k] = static_cast<float>(s.w[k]);
    }
  };
  const int walls = s.walls();
  const bool velocities = also == Floats::velocities;
#pragma omp parallel for schedule(static)
  for (int k = reordered ? 0 : walls; k < live; ++k)
    write(k, positions, velocities || k < walls);  // walls never move: written with the order
  if (also == Floats::pressures) {
#pragma omp parallel for schedule(static)
    for (int k = 0; k < live; ++k) fp[k] = static_cast<float>(s.p[k]);
  }
  s.floats_built = s.list_builds;
  s.float_positions = true;
}

}  // namespace mps::cluster_hwy_mixed
