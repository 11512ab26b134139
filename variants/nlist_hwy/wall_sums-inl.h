// nlist_hwy's walls' number densities from the fluid's walk, once per Highway target: walls
// have no lists; each fluid-wall pair inside re met in the fluid's walk adds its weight to the
// wall, as an integer in units of 2^-48 (each weight rounded once, by at most 2^-49, about
// 1e-16 of n0), each thread into its own array, so a wall's sum does not depend on which
// thread or in what order its pairs come: the same bits for any thread count or schedule, as
// nlist_avx512's. The walk only appends (wall, weight) to a small buffer; the buffer is added to
// the sums when full and after the walk, away from the gathers.
#if defined(MPS_NLIST_HWY_WALL_SUMS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef MPS_NLIST_HWY_WALL_SUMS_INL_H_
#undef MPS_NLIST_HWY_WALL_SUMS_INL_H_
#else
#define MPS_NLIST_HWY_WALL_SUMS_INL_H_
#endif

#include <cstddef>

#include "kernels/parallel_region.hpp"
#include "variants/common/nlist_wall_sums.hpp"
#include "variants/nlist_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {
namespace {

using nlist_wall_sums::kWallSumScale;

using WallSums = nlist_wall_sums::WallSums<8, nlist_wall_sums::RoundScaledByLlrint>;

// Appends the in-range weights w of slot b whose neighbour is a wall.
HWY_INLINE void add_to_walls(WallSums& mine, const Slot& b, M in_range, V w) {
  const D d;
  const M to_walls = hn::And(in_range, hn::RebindMask(d, hn::Lt(b.idx, hn::Set(DI(), mine.walls))));
  if (hn::AllFalse(d, to_walls)) return;
#if MPS_HWY_AVX512
  // Compressed in registers, whole vectors stored (the buffer has the room).
  const DI32 di32;
  hn::StoreU(hn::Compress(b.idx32, hn::Mask<DI32>{to_walls.raw}), di32,
             mine.wall + mine.count);  // the same 8 mask bits
  hn::StoreU(hn::Compress(hn::Mul(w, hn::Set(d, kWallSumScale)), to_walls), d,
             mine.scaled + mine.count);
  mine.count += static_cast<int>(hn::CountTrue(d, to_walls));
#else
  HWY_ALIGN int64_t idx[8];
  HWY_ALIGN double scaled[8];
  uint8_t bits = 0;
  hn::Store(b.idx, DI(), idx);
  hn::Store(hn::Mul(w, hn::Set(d, kWallSumScale)), d, scaled);
  hn::StoreMaskBits(d, to_walls, &bits);
  for (unsigned m = bits; m; m &= m - 1) {
    const int l = __builtin_ctz(m);
    mine.wall[mine.count] = static_cast<int>(idx[l]);
    mine.scaled[mine.count++] = scaled[l];
  }
#endif
  if (mine.count > WallSums::kCapacity - 8) mine.flush();
}

// One slot's number-density terms: into ni for the lanes' particles, and to their walls.
HWY_INLINE void add_number_density(WallSums& mine, const Slot& b, V re, V re2, V& ni) {
  const M in_range = hn::And(b.live, hn::Lt(b.dist2, re2));
  const V w = hn::IfThenElseZero(in_range, weight_from_inverse(inverse_distance(b.dist2), re));
  ni = add_where(in_range, ni, w);
  add_to_walls(mine, b, in_range, w);
}

// Each wall's whole number density into fluid_density: its wall-wall part plus the fluid part
// the threads summed, and the sums cleared (inside the parallel region after the walk: every
// thread, with its WallSums).
inline void finish_wall_densities(NlistState& s, WallSums& mine, int thread, int threads) {
  const auto [first, last] = nlist_wall_sums::flush_wall_sums(s, mine, thread, threads);
  const std::size_t stride = static_cast<std::size_t>(s.walls());
  const int walls = s.walls();
#pragma omp for schedule(static)
  for (int k = 0; k < walls; ++k) {
    if (k < first || k > last) {  // no fluid reached it: its wall-wall part alone
      s.fluid_density[k] = s.wall_density_sorted[k];
      continue;
    }
    long long total = 0;
    for (int t = 0; t < threads; ++t) {
      long long& part = s.wall_sum[t * stride + k];
      total += part;
      part = 0;
    }
    s.fluid_density[k] = s.wall_density_sorted[k] + static_cast<double>(total) / kWallSumScale;
  }
}

// The fluid's groups by the tuning's schedule, each thread adding to its own wall sums:
// body(g, l0, lanes, sums) for each vector holding fluid; then after() on every thread (it
// may hold work-shared loops) and the walls' whole densities.
template <class Body, class After>
HWY_INLINE void walk_fluid_summing_walls(NlistState& s, Body&& body, After&& after) {
  const int threads = omp_get_max_threads();
  s.fluid_density.resize(s.size());
  nlist_wall_sums::size_wall_sums(s, threads);
  nlist_schedule::prepare_claims(s, threads);
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel num_threads(threads)
    {
      const int thread = omp_get_thread_num();
      WallSums mine;
      nlist_wall_sums::attach_wall_sums(s, thread, mine);
      for_fluid_vectors(s,
                        [&](int g, int l0, unsigned lanes) HWY_ATTR { body(g, l0, lanes, mine); });
#pragma omp barrier
      after();
      finish_wall_densities(s, mine, thread, threads);
    }
  }
}

}  // namespace
}  // namespace mps::nlist_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // MPS_NLIST_HWY_WALL_SUMS_INL_H_
