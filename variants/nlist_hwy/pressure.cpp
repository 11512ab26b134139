// nlist_hwy pressure (MkPrs): the equation of state, a vector of particles at a time, on the
// number densities collision's walk summed (the fluid's over their lists, each wall's fixed
// wall-wall part plus what the fluid's walk added to it: walls have no lists); when collision
// did not run on these positions (output steps, scenes without collision), the same walk
// without the collision test first. Walls the list build found dry (when the scene skips
// them) get P = 0.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/pressure.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "kernels/parallel_region.hpp"
#include "variants/nlist_hwy/lanes-inl.h"
#include "variants/nlist_hwy/wall_sums-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {

namespace {

// What collision's walk sums, alone.
void sum_number_densities(NlistHwyState& s) {
  const V re = hn::Set(D(), s.params.re), re2 = hn::Set(D(), s.params.re2);
  const int n = static_cast<int>(s.size());
  walk_fluid_summing_walls(
      s,
      [&](int g, int l0, unsigned lanes, WallSums& mine) HWY_ATTR {
        V ni = hn::Zero(D());
        for_each_slot(s, g, l0, lanes,
                      [&](const Slot& b) HWY_ATTR { add_number_density(mine, b, re, re2, ni); });
        store_lanes(ni, mask_of(lanes), s.fluid_density.data() + 8 * g + l0, n - 8 * g - l0);
      },
      [] {});
}

}  // namespace

void pressure_on(NlistHwyState& s) {
  ensure_list(s);
  if (!s.fluid_density_ready) sum_number_densities(s);
  s.fluid_density_ready = false;
  const Params& p = s.params;
  const int groups = (s.live + 7) / 8, n = static_cast<int>(s.size());
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel for schedule(static)
    for (int g = 0; g < groups; ++g) {
      const unsigned present = group_bits(s, g, true), wet = without_dry_walls(s, g, present);
      for_each_vector(present, [&](int l0, unsigned lanes) HWY_ATTR {
        const D d;
        const int k = 8 * g + l0;
        const M wet_lanes = mask_of((wet >> l0) & lanes);
        const V ni = load_lanes(s.fluid_density.data() + k, n - k);
        // pressure_of lane by lane: (n - n0) A2 rho where n > n0, else 0 (and 0 for dry walls).
        const V n0 = hn::Set(d, p.n0);
        const M compressed = hn::And(wet_lanes, hn::Gt(ni, n0));
        const V prs = hn::IfThenElseZero(
            compressed, hn::Mul(hn::Mul(hn::Sub(ni, n0), hn::Set(d, p.A2)), hn::Set(d, p.density)));
        store_lanes(prs, mask_of(lanes), s.p.data() + k, n - k);
      });
    }
  }
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy, NlistHwyState, pressure)
#endif
