// cluster_hwy number densities, once per Highway target: the walls' start from their wall-wall
// part (summed once: walls never move), the fluid's from 0, and each listed pair within re adds
// w to both of its particles (a wall j too: walls have no lists of their own).
#if defined(MPS_CLUSTER_HWY_DENSITY_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef MPS_CLUSTER_HWY_DENSITY_INL_H_
#undef MPS_CLUSTER_HWY_DENSITY_INL_H_
#else
#define MPS_CLUSTER_HWY_DENSITY_INL_H_
#endif

#include "variants/cluster_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {
namespace {

using nlist_hwy::HWY_NAMESPACE::weight_from_inverse;

// fluid_density before a walk adds the pairs' weights (a parallel loop of its own).
inline void start_densities(ClusterHwyState& s) {
  const int n = static_cast<int>(s.size()), walls = s.walls();
  s.fluid_density.resize(n);
  double* const density = s.fluid_density.data();
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) density[k] = k < walls ? s.wall_density_sorted[k] : 0.0;
}

// One piece's number-density terms: w on the lanes of m within re, into i's sum (quantity q)
// and to the j particles.
template <int K>
HWY_INLINE void add_density(RowSums<K>& sums, int q, const JPiece& j, M4 live, V4 dist2, V4 inv,
                            V4 re, V4 re2, double* density) {
  const M4 m = hn::And(live, hn::Lt(dist2, re2));
  const V4 w = weight_from_inverse(inv, re);
  sums.add(q, j.l0, m, w);
  add_to_piece(j, m, w, density);
}

}  // namespace
}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // MPS_CLUSTER_HWY_DENSITY_INL_H_
