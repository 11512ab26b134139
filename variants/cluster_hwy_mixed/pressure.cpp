// cluster_hwy_mixed pressure (MkPrs): nlist_hwy's equation of state in double on the number
// densities collision's float walk summed; when collision did not run on these positions
// (output steps, scenes without collision), the same float walk without the collision test first.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy_mixed/pressure.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/cluster_hwy_mixed/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy_mixed::HWY_NAMESPACE {

void pressure_on(ClusterHwyMixedState& s) {
  cluster_hwy::ensure_cluster_list(s);
  if (s.fluid_density_ready) return;
  write_floats(s, Floats::positions);
  fp64::start_densities(s);
  double* const density = s.fluid_density.data();
  fp64::for_each_i_row(
      s, [&](const IRow& i, const int* fj, int nf, const int* wj, int nw) HWY_ATTR {
        const VF re = hn::Set(DF(), static_cast<float>(s.params.re)),
                 re2 = hn::Set(DF(), static_cast<float>(s.params.re2));
        RowSums<1> sums;
        for_each_float_pair(
            s, i, fj, nf, wj, nw,
            [&](const Pieces& j, MF live, VF, VF, VF, VF dist2, VF inv, bool)
                MPS_INLINE_LAMBDA { add_density(j, live, dist2, inv, re, re2, sums, 0, density); });
        density[i.k] += sums.total(0);
      });
  s.fluid_density_ready = true;
}

}  // namespace mps::cluster_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/kernels.hpp"
namespace mps::cluster_hwy_mixed {

HWY_EXPORT(pressure_on);
void pressure(ClusterHwyMixedState& s) {
  HWY_DISPATCH_TABLE(pressure_on)[s.dispatch](s);
  nlist_hwy::pressure(s);  // the equation of state on the densities just summed
}

}  // namespace mps::cluster_hwy_mixed
#endif
