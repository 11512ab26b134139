// nlist_hwy_mixed bucket build: nlist_hwy's counting sort (walls first, once), then the float
// pairs the neighbour walks gather, rewritten from the sorted double state (the walls' once).
#include "variants/nlist_hwy/kernels.hpp"
#include "variants/nlist_hwy_mixed/kernels.hpp"

namespace mps::nlist_hwy_mixed {

namespace {

void pack_range(NlistHwyMixedState& s, int lo, int hi) {
  const double* o = s.params.domain_min.data();
  float *xy = s.xy.data(), *zw = s.zw.data(), *uv = s.uv.data();
#pragma omp parallel for schedule(static)
  for (int k = lo; k < hi; ++k) {
    xy[2 * k] = static_cast<float>(s.x[k] - o[0]), xy[2 * k + 1] = static_cast<float>(s.y[k] - o[1]);
    zw[2 * k] = static_cast<float>(s.z[k] - o[2]), zw[2 * k + 1] = static_cast<float>(s.w[k]);
    uv[2 * k] = static_cast<float>(s.u[k]), uv[2 * k + 1] = static_cast<float>(s.v[k]);
  }
}

}  // namespace

void pack(NlistHwyMixedState& s) {
  const std::size_t floats = 16 * ((s.size() + 7) / 8);  // whole groups: a walk loads a vector of pairs
  if (s.xy.size() != floats)
    for (auto* a : {&s.xy, &s.zw, &s.uv, &s.zp}) a->assign(floats, 0.0f);
  if (!s.walls_packed) {
    pack_range(s, 0, s.walls());
    s.walls_packed = s.walls_sorted;  // before the first sort they are not yet in place
  }
  pack_range(s, s.walls(), s.live);  // ghosts are in no list
  s.positions_stale = s.velocities_stale = false;
  s.packed_at_rebuild = s.list_rebuilds;
}

void ensure_pairs(NlistHwyMixedState& s, bool velocities) {
  if (s.positions_stale || s.packed_at_rebuild != s.list_rebuilds || (velocities && s.velocities_stale)) pack(s);
}

void bucket(NlistHwyMixedState& s) {
  nlist_hwy::bucket(s);
  pack(s);
}

}  // namespace mps::nlist_hwy_mixed
