// nlist_hwy bucket build (in a run, at the first step only: update1 sorts after moving the
// fluid): the stable counting sort of nlist_avx512 by (kind, bucket): the walls in bucket order,
// then the fluid, then the ghosts, so each bucket of a kind, and each row of 3 neighbouring
// buckets, is one contiguous range. Walls never move: after the first sort only the fluid and
// the ghosts after them are sorted. Per-thread counts over contiguous ranges (under the affinity
// schedule each thread's share), a scan over (key, thread), the scatter, then every array
// permuted in parallel, the list build's float and reference coordinates written alongside.
// The first pass makes update1's move (Highway lanes); the rest moves memory (plain loops).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/nlist_hwy/bucket.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include "variants/nlist_hwy/lanes-inl.h"
#include "variants/nlist_hwy/moves-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::nlist_hwy::HWY_NAMESPACE {

// move_fluid: update1's move first, in the same pass.
void sort_by_bucket_on(NlistHwyState& s, bool move_fluid) {
  s.fluid_density_ready = false;  // by sorted index
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const int first = s.phase.walls_sorted() ? s.walls() : 0;
  const int key0 = s.phase.walls_sorted() ? p.buckets : 0;  // the range's keys: [key0, 2B]
  const int keys = 2 * p.buckets + 1 - key0;                // counted from key0
  const int threads = omp_get_max_threads();
  s.key.resize(n), s.order.resize(n), s.sorted_key.resize(n);
  std::vector<int> count(static_cast<std::size_t>(threads) * keys, 0), start(keys + 1, 0);
  AlignedVector<double>* doubles[] = {&s.x, &s.y,  &s.z,  &s.u,  &s.v,
                                      &s.w, &s.ax, &s.ay, &s.az, &s.p};
  s.sort_doubles.resize(10);
  for (auto& a : s.sort_doubles) a.resize(n);
  s.sort_type.resize(n), s.sort_id.resize(n);
  AlignedVector<float>* as_float[] = {&s.xf, &s.yf, &s.zf};
  AlignedVector<double>* at_build[] = {&s.x0, &s.y0, &s.z0};
  for (int a = 0; a < 3; ++a) as_float[a]->resize(n), at_build[a]->resize(n);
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
        for (int l = 0; l < here; ++l) fluid |= static_cast<unsigned>(s.type[k + l] == kFluid) << l;
        if (fluid) provisional_move_lanes(s, k, fluid);
      }
      for (int j = k; j < k + here;
           ++j) {  // after any leave: a wall's bucket, the fluid's after, ghosts last
        const int type = s.type[j];
        const int key =
            type == kGhost ? 2 * p.buckets
                           : bucket_of(p, s.x[j], s.y[j], s.z[j]) + (type == kWall ? 0 : p.buckets);
        s.key[j] = key - key0;
        ++mine[key - key0];
      }
    }
#pragma omp barrier
#pragma omp single
    {
      // Key-major over (key, thread): each thread's particles of a key after the earlier threads'.
      int offset = first;
      for (int b = 0; b < keys; ++b) {
        start[b] = offset;
        for (int q = 0; q < threads; ++q) {
          int& c = count[static_cast<std::size_t>(q) * keys + b];
          const int here = c;
          c = offset;
          offset += here;
        }
      }
      start[keys] = n;
    }
    for (int k = lo; k < hi; ++k) s.order[mine[s.key[k]]++] = k;
#pragma omp barrier
    for (int a = 0; a < 10; ++a)
      for (int j = lo; j < hi; ++j) s.sort_doubles[a][j] = (*doubles[a])[s.order[j]];
    for (int j = lo; j < hi; ++j) {
      const int from = s.order[j];
      s.sort_type[j] = s.type[from];
      s.sort_id[j] = s.id[from];
      s.where[s.id[from]] = j;
      s.sorted_key[j] = s.key[from] + key0;
    }
#pragma omp barrier
    for (int a = 0; a < 10; ++a) {
      double* const to = doubles[a]->data();
      const double* const from = s.sort_doubles[a].data();
      for (int j = lo; j < hi; ++j) to[j] = from[j];
    }
    for (int a = 0; a < 3; ++a) {
      const double* const from = s.sort_doubles[a].data();
      double* const listed = at_build[a]->data();
      float* const relative = as_float[a]->data();
      for (int j = lo; j < hi; ++j)
        listed[j] = from[j], relative[j] = static_cast<float>(from[j] - p.domain_min[a]);
    }
    for (int j = lo; j < hi; ++j) s.type[j] = s.sort_type[j], s.id[j] = s.sort_id[j];
  }
  std::copy(start.begin(), start.end() - 1, s.bucket_start.begin() + key0);
  s.live = start[keys - 1];
  s.phase.sorted();  // the float and reference coordinates of every particle written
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
  s.fluid_density_ready = false;
  // Else only update2's a dt^2 moved them since update1 sorted.
  if (!s.phase.set_up_by_update1()) sort_by_bucket(s, false);
}

}  // namespace mps::nlist_hwy
#endif
