// nlist_hwy correction (UpPcl2): u += a dt; x += a dt^2; a = 0; out-of-domain check. The lists'
// check rides along: each fluid particle's distance from where its list was built.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/update2.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "kernels/parallel_region.hpp"
#include "variants/nlist_hwy/lanes-inl.h"
#include "variants/nlist_hwy/moves-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {

void update2_on(NlistHwyState& s) {
  const int first = s.walls();  // walls never move: sorted first
  s.moved_by.resize(s.live);
  double worst = 0.0;
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel reduction(max : worst)
    {
      const auto [lo, hi] =
          nlist_schedule::my_part(s, first, s.live, 8, omp_get_thread_num(), omp_get_num_threads());
      // Groups of 8 from lo (a multiple of 8 unless it is the first fluid particle).
      for (int k = lo; k < hi; k += 8) {
        const int count = std::min(8, hi - k);
        unsigned bits = 0;
        for (int l = 0; l < count; ++l) bits |= static_cast<unsigned>(s.type[k + l] == kFluid) << l;
        const int n = static_cast<int>(hn::Lanes(D()));
        for (int l0 = 0; l0 < count; l0 += n)
          if (const unsigned lanes = (bits >> l0) & ((1u << n) - 1))
            worst = std::max(worst, correct_lanes(s, k + l0, lanes));
      }
    }
  }
  s.worst_move = worst;
  s.phase.moved_by_update2();
  s.fluid_density_ready = false;
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "variants/nlist_hwy/dispatch.hpp"
MPS_HWY_DISPATCHED(mps::nlist_hwy, NlistHwyState, update2)
#endif
