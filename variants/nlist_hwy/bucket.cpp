// nlist_hwy bucket build (in a run, at the first step only: update1 sorts after moving the
// fluid): the stable counting sort of nlist_avx512 by (kind, bucket): the walls in bucket order,
// then the fluid, then the ghosts, so each bucket of a kind, and each row of 3 neighbouring
// buckets, is one contiguous range. Walls never move: after the first sort only the fluid and
// the ghosts after them are sorted. Per-thread counts over contiguous ranges (under the affinity
// schedule each thread's share), a scan over (key, thread), the scatter, then every array
// permuted in parallel, the list build's float and reference coordinates written alongside.
// The first pass makes update1's move (Highway lanes); the rest moves memory (plain loops,
// variants/common/nlist_sort.hpp).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/bucket.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "kernels/parallel_region.hpp"
#include "variants/common/nlist_sort.hpp"
#include "variants/nlist_hwy/lanes-inl.h"
#include "variants/nlist_hwy/moves-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {

// move_fluid: update1's move first, in the same pass.
void sort_by_bucket_on(NlistHwyState& s, bool move_fluid) {
  s.fluid_density_ready = false;  // by sorted index
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const nlist_sort::SortRange range = nlist_sort::sort_range(s);
  const int first = range.first, key0 = range.key0, keys = range.keys;
  const int threads = omp_get_max_threads();
  nlist_sort::size_scratch(s, n);
  std::vector<int> count(static_cast<std::size_t>(threads) * keys, 0), start(keys + 1, 0);
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      const auto [lo, hi] = nlist_schedule::my_part(s, first, n, 8, t, threads);
      int* const mine = count.data() + static_cast<std::size_t>(t) * keys;
      const int lanes = static_cast<int>(hn::Lanes(D()));
      for (int k = lo; k < hi; k += lanes) {
        const int here = std::min(lanes, hi - k);
        if (move_fluid) {
          unsigned fluid = 0;
          for (int l = 0; l < here; ++l)
            fluid |= static_cast<unsigned>(s.type[k + l] == kFluid) << l;
          if (fluid) provisional_move_lanes(s, k, fluid);
        }
        for (int j = k; j < k + here;
             ++j) {  // after any leave: a wall's bucket, the fluid's after, ghosts last
          const int type = s.type[j];
          const int key = type == kGhost ? 2 * p.buckets
                                         : bucket_of(p, s.x[j], s.y[j], s.z[j]) +
                                               (type == kWall ? 0 : p.buckets);
          s.key[j] = key - key0;
          ++mine[key - key0];
        }
      }
#pragma omp barrier
#pragma omp single
      {
        // Key-major over (key, thread): each thread's particles of a key after the earlier
        // threads'.
        int offset = first;
        for (int b = 0; b < keys; ++b)
          offset = nlist_sort::place_key(count, start, keys, threads, b, offset);
        start[keys] = n;
      }
      for (int k = lo; k < hi; ++k) s.order[mine[s.key[k]]++] = k;
#pragma omp barrier
      nlist_sort::permute_to_scratch(s, true, key0, lo, hi);
#pragma omp barrier
      nlist_sort::copy_back_from_scratch(s, true, lo, hi);
    }
  }
  nlist_sort::finish_sort(s, start, key0, keys);
}

}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "kernels/phase.hpp"
#include "variants/nlist_hwy/dispatch.hpp"
namespace mps::nlist_hwy {

HWY_EXPORT(sort_by_bucket_on);
void sort_by_bucket(NlistHwyState& s, bool move_fluid) {
  const Phase phase(Kernel::sort);
  HWY_DISPATCH_TABLE(sort_by_bucket_on)[s.dispatch](s, move_fluid);
}

void bucket(NlistHwyState& s) {
  nlist_sort::sort_unless_set_up(s, [&] { sort_by_bucket(s, false); });
}

}  // namespace mps::nlist_hwy
#endif
