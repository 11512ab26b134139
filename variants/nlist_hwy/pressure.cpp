// nlist_hwy pressure (MkPrs): the equation of state, a vector of particles at a time. The
// fluid's number density comes from collision's walk when it has just summed it (the same
// positions); else, and for the walls, from a walk of their lists (a wall's holds only fluid:
// its wall-wall part never changes and was summed once). Dry walls (when the scene skips
// them) get P = 0 without a walk.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/pressure.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {

void pressure_on(NlistHwyState& s) {
  ensure_list(s);
  const Params& p = s.params;
  const int groups = (s.live + 7) / 8, n = static_cast<int>(s.size());
  const bool fluid_summed = s.fluid_density_ready;
  s.fluid_density_ready = false;
  nlist_schedule::prepare_claims(s, omp_get_max_threads());
#pragma omp parallel
  nlist_schedule::for_groups(s, 0, groups, [&](int g) HWY_ATTR {
    const unsigned present = group_bits(s, g, true), wet = without_dry_walls(s, g, present);
    const unsigned fluid = group_bits(s, g, false);
    for_each_vector(present, [&](int l0, unsigned lanes) HWY_ATTR {
      const D d;
      const int k = 8 * g + l0;
      const unsigned wet_lanes = (wet >> l0) & lanes, summed = fluid_summed ? (fluid >> l0) & lanes : 0u;
      const V re = hn::Set(d, p.re), re2 = hn::Set(d, p.re2);
      V sum = hn::Zero(d);
      if (const unsigned walk = wet_lanes & ~summed)
        for_each_slot(s, g, l0, walk, [&](const Slot& b) HWY_ATTR {
          const M m = hn::And(b.live, hn::Lt(b.dist2, re2));
          sum = add_where(m, sum, weight_from_inverse(inverse_distance(b.dist2), re));
        });
      // A wall's wall-wall part (0 for the fluid) plus the listed part; the fluid's from collision.
      HWY_ALIGN double start[8] = {0};
      for (int l = 0; l < static_cast<int>(hn::Lanes(d)); ++l)
        if ((wet_lanes >> l) & 1) start[l] = s.wall_density[s.id[k + l]];  // by particle id: 0 for the fluid
      V ni = hn::Add(hn::Load(d, start), sum);
      if (summed) ni = hn::IfThenElse(mask_of(summed), load_lanes(s.fluid_density.data() + k, n - k), ni);
      // pressure_of lane by lane: (n - n0) A2 rho where n > n0, else 0 (and 0 for dry walls).
      const V n0 = hn::Set(d, p.n0);
      const M compressed = hn::And(mask_of(wet_lanes), hn::Gt(ni, n0));
      const V prs = hn::IfThenElseZero(compressed, hn::Mul(hn::Mul(hn::Sub(ni, n0), hn::Set(d, p.A2)), hn::Set(d, p.density)));
      store_lanes(prs, mask_of(lanes), s.p.data() + k, n - k);
    });
  });
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
namespace mps::nlist_hwy {
MPS_HWY_DISPATCHED(pressure)
}  // namespace mps::nlist_hwy
#endif
