// cluster_hwy pressure (MkPrs): nlist_hwy's equation of state on the number densities
// collision's walk summed; when collision did not run on these positions (output steps, scenes
// without collision), the same walk without the collision test first.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy/pressure.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/cluster_hwy/density-inl.h"
#include "variants/cluster_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {

namespace {

void sum_number_densities(ClusterHwyState& s) {
  start_densities(s);
  double* const density = s.fluid_density.data();
  for_each_i_row(s, [&](const IRow& i, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
    const V4 re = hn::Set(D4(), s.params.re), re2 = hn::Set(D4(), s.params.re2);
    RowSums<1> sums;
    for_each_pair(
        s, i, fj, nf, wj, nw,
        [&](const JPiece& j, M4 live, V4, V4, V4, V4 dist2, V4 inv, bool)
            MPS_INLINE_LAMBDA { add_density(sums, 0, j, live, dist2, inv, re, re2, density); });
    density[i.k] += sums.total(0);
  });
  s.fluid_density_ready = true;
}

}  // namespace

void pressure_on(ClusterHwyState& s) {
  ensure_cluster_list(s);
  if (!s.fluid_density_ready) sum_number_densities(s);
}

}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/kernels.hpp"
namespace mps::cluster_hwy {

HWY_EXPORT(pressure_on);
void pressure(ClusterHwyState& s) {
  HWY_DISPATCH_TABLE(pressure_on)[s.dispatch](s);
  nlist_hwy::pressure(s);  // the equation of state on the densities just summed
}

}  // namespace mps::cluster_hwy
#endif
