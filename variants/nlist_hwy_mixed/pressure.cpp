// nlist_hwy_mixed pressure (MkPrs): nlist_hwy's equation of state in double on the number
// densities collision's float walk summed; when collision did not run on these positions
// (output steps, scenes without collision), the same walk without the collision test first,
// so pressure is the same with or without collision.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy_mixed/pressure.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy_mixed/float_lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy_mixed::HWY_NAMESPACE {

void pressure_on(NlistHwyMixedState& s) {
  nlist_hwy::ensure_list(s);
  if (!s.fluid_density_ready) {
    ensure_pairs(s, false);
    const VF re = hn::Set(DF(), static_cast<float>(s.params.re)),
             re2 = hn::Set(DF(), static_cast<float>(s.params.re2));
    const int n = static_cast<int>(s.size());
    fp64::walk_fluid_summing_walls(
        s,
        [&](int g, int l0, unsigned lanes, fp64::WallSums& mine) HWY_ATTR {
          VF ni = hn::Zero(DF());
          for_each_slot_pair(s, g, l0, lanes, s.zw.data(), [&](const Slots& b) HWY_ATTR {
            add_number_density(mine, b, re, re2, ni);
          });
          fp64::store_lanes(fold_to_double(ni), fp64::mask_of(lanes),
                            s.fluid_density.data() + 8 * g + l0, n - 8 * g - l0);
        },
        [] {});
    s.fluid_density_ready = true;
  }
  nlist_hwy::pressure(s);  // takes the densities just summed
}

// simd inverse_distance on n values, for the accuracy test.
void inverse_distances_on(const float* dist2, float* out, int n) {
  const DF d;
  const int step = static_cast<int>(hn::Lanes(d));
  for (int i = 0; i + step <= n; i += step)
    hn::StoreU(inverse_distance(hn::LoadU(d, dist2 + i)), d, out + i);
}

}  // namespace mps::nlist_hwy_mixed::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy_mixed, NlistHwyMixedState, pressure)
namespace mps::nlist_hwy_mixed {
HWY_EXPORT(inverse_distances_on);
void inverse_distances(std::size_t dispatch, const float* dist2, float* out, int n) {
  HWY_DISPATCH_TABLE(inverse_distances_on)[dispatch](dist2, out, n);
}
}  // namespace mps::nlist_hwy_mixed
#endif
