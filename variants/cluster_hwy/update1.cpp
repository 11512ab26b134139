// cluster_hwy provisional update (UpPcl1): u += (a + g) dt; x += u dt; a = 0; out-of-domain
// check (nlist_hwy's moves), in place: the particles keep their clusters until the list expires
// (the next walk checks it).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy/update1.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/cluster_hwy/lanes-inl.h"
#include "variants/nlist_hwy/moves-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {

void update1_on(ClusterHwyState& s) {
  using nlist_hwy::HWY_NAMESPACE::D;
  const int first = s.walls(), live = s.live;  // walls never move: sorted first
  const int n = static_cast<int>(hn::Lanes(D()));
#pragma omp parallel for schedule(static)
  for (int k = first - first % 8; k < live; k += 8)
    for (int l0 = 0; l0 < 8; l0 += n) {
      unsigned lanes = 0;
      for (int l = 0; l < n; ++l) {
        const int q = k + l0 + l;
        lanes |= static_cast<unsigned>(q >= first && q < live && s.type[q] == kFluid) << l;
      }
      if (lanes) nlist_hwy::HWY_NAMESPACE::provisional_move_lanes(s, k + l0, lanes);
    }
  s.phase.moved_by_update1();
  s.fluid_density_ready = false;
}

}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::cluster_hwy, ClusterHwyState, update1)
#endif
