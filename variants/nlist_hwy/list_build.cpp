// nlist_hwy list build, the target-independent parts (baseline; list_build_lanes.cpp: the tests).
#include "variants/nlist_hwy/list_build.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "kernels/dry_walls.hpp"
#include "kernels/pair_interactions.hpp"
#include "kernels/parallel_region.hpp"
#include "kernels/particles.hpp"
#include "variants/common/nlist_sort.hpp"

namespace mps::nlist_hwy {

namespace {

// The fluid's keys come after the walls' (B of each).
int rows_base(const Params& p, bool fluid_rows) {
  return fluid_rows ? p.buckets : 0;
}

template <class Row>
void for_each_row(const NlistState& s, int key, Row&& row) {
  const Params& p = s.params;
  const bool fluid = key >= p.buckets;
  const int b = fluid ? key - p.buckets : key;
  for (int kind = 0; kind <= static_cast<int>(fluid); ++kind)  // the fluid's rows, then the walls'
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const int r = rows_base(p, kind == 0) + b + dz * p.nbxy + dy * p.nbx - 1;
        row(s.bucket_start[r], s.bucket_start[r + 3]);
      }
}

int candidates_of_key(const NlistState& s, int key) {
  int total = 0;
  for_each_row(s, key, [&](int first, int end) { total += end - first; });
  return total;
}

// The wall-wall part of every wall's number density (walls never move), as pressure sums it
// (weight from 1/r): once, after the walls' first sort.
void sum_wall_density(NlistState& s) {
  const Params& p = s.params;
  const int walls = s.walls();
  if (s.walls_unchanged && static_cast<int>(s.wall_density_sorted.size()) == walls) {
    for (int k = 0; k < walls; ++k) s.wall_density[s.id[k]] = s.wall_density_sorted[k];
    return;  // the same walls loaded again: the same sums (NlistState::loaded_walls)
  }
  s.wall_density_sorted.assign(walls, 0.0);
  long pairs = 0;
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel for schedule(dynamic, 64) reduction(+ : pairs)
    for (int k = 0; k < walls; ++k) {
      const int b = bucket_of(p, s.x[k], s.y[k], s.z[k]);
      double n = 0.0;
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy) {
          const int r = b + dz * p.nbxy + dy * p.nbx - 1;
          for (int j = s.bucket_start[r]; j < s.bucket_start[r + 3]; ++j) {
            if (j == k) continue;
            const double d2 =
                separation2(s.x[j] - s.x[k], s.y[j] - s.y[k], s.z[j] - s.z[k], p.min_dist2);
            if (!in_range(d2, p.re2)) continue;
            n += weight_from_inverse(1.0 / std::sqrt(d2), p.re);
            ++pairs;
          }
        }
      s.wall_density[s.id[k]] = s.wall_density_sorted[k] = n;
    }
  }
  s.static_wall_pairs = pairs;
}

}  // namespace

void collect_candidates(const NlistState& s, int key, CandidateRun& run) {
  const std::size_t need = static_cast<std::size_t>(candidates_of_key(s, key)) + kOverrun;
  if (run.x.size() < need)
    run.x.resize(need), run.y.resize(need), run.z.resize(need), run.idx.resize(need);
  int at = 0;
  for_each_row(s, key, [&](int first, int end) {
    std::copy(s.xf.begin() + first, s.xf.begin() + end, run.x.begin() + at);
    std::copy(s.yf.begin() + first, s.yf.begin() + end, run.y.begin() + at);
    std::copy(s.zf.begin() + first, s.zf.begin() + end, run.z.begin() + at);
    for (int j = first; j < end; ++j) run.idx[at++] = j;
  });
  run.count = at;
  // A whole vector past the end, too far from anything to be near.
  for (std::size_t q = at; q < at + kOverrun; ++q)
    run.x[q] = run.y[q] = run.z[q] = std::numeric_limits<float>::infinity(), run.idx[q] = 0;
}

bool needs_list(NlistState& s, const std::vector<unsigned char>& wet, int k) {
  if (k >= s.live) return false;
  const int type = s.type[k];
  if (type == kGhost) return false;
  s.dry[k] = dry_wall(s.params, wet, type, s.x[k], s.y[k], s.z[k]);
  // Walls have no lists where their densities come from the fluid's walk.
  return !s.dry[k] && (type == kFluid || !s.walls_from_fluid_walk);
}

std::vector<unsigned char> prepare_build(NlistState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  s.dry.assign(n, 0);
  if (s.phase.walls_sorted() && !s.phase.walls_prepared()) {
    sum_wall_density(s);
    s.phase.walls_prepared_now();
  }
  if (!s.phase.coordinates_fresh()) nlist_sort::write_list_coordinates(s, 0, true);
  return wet_buckets_if_skipping(p, s.live, s.type.data(), s.x.data(), s.y.data(), s.z.data(), 1);
}

std::vector<std::size_t> size_lists(NlistState& s, int threads) {
  const int live = s.live, groups = (live + 7) / 8;
  s.ell_offset.assign(groups, 0);
  s.ell_length.assign(groups, 0);
  std::vector<std::size_t> room_before(groups + 1, 0);
  {
    const ParallelRegionTimer timed_region;
#pragma omp parallel for schedule(static)
    for (int g = 0; g < groups; ++g) {
      int most = 0, key = -1, of_key = 0;
      for (int k = 8 * g; k < std::min(8 * g + 8, live); ++k) {
        if (s.type[k] == kGhost || (s.type[k] == kWall && s.walls_from_fluid_walk)) continue;
        if (s.sorted_key[k] != key) key = s.sorted_key[k], of_key = candidates_of_key(s, key);
        most = std::max(most, of_key);
      }
      room_before[g + 1] =
          most ? static_cast<std::size_t>(most) + kOverrun : 0;  // a group of walls: none
    }
  }
  for (int g = 0; g < groups; ++g) room_before[g + 1] += room_before[g];
  const std::size_t rooms = room_before[groups];
  if (s.ell.size() < 8 * rooms) s.ell.resize(10 * rooms);  // 25 % slack: lists grow slowly
  // Each thread's share: groups of about equal rooms (the lists' work), for every kernel until
  // the next build.
  if (s.affinity) s.share = affinity_shares(room_before, threads);
  return room_before;
}

std::vector<int> affinity_shares(const std::vector<std::size_t>& room_before, int threads) {
  const std::size_t rooms = room_before.back();
  const int groups = static_cast<int>(room_before.size()) - 1;
  std::vector<int> share(threads + 1, groups);
  for (int q = 0; q < threads; ++q)
    share[q] = static_cast<int>(
        std::lower_bound(room_before.begin(), room_before.end() - 1, rooms * q / threads) -
        room_before.begin());
  return share;
}

void finish_build(NlistState& s, const std::vector<std::size_t>& room_before) {
  s.ell_used = 8 * room_before.back();
  s.phase.lists_built();
  ++s.list_builds;
  // The thread model's input: how evenly the affinity schedule's shares for more threads than
  // this machine has would split these lists' slots (each a vector of 8 lanes in every walk).
  std::vector<double> slots_before(room_before.size(), 0.0);
  for (std::size_t g = 0; g < s.ell_length.size(); ++g)
    slots_before[g + 1] = slots_before[g] + s.ell_length[g];
  s.thread_split_sum.resize(kThreadSplitCounts.size(), 0.0);
  for (std::size_t c = 0; c < kThreadSplitCounts.size(); ++c) {
    const int threads = kThreadSplitCounts[c];
    const std::vector<int> share = affinity_shares(room_before, threads);
    double most = 0;
    for (int q = 0; q < threads; ++q)
      most = std::max(most, slots_before[share[q + 1]] - slots_before[share[q]]);
    const double mean = slots_before.back() / threads;
    s.thread_split_sum[c] += mean > 0 ? most / mean : 1.0;
  }
  ++s.thread_split_builds;
}

}  // namespace mps::nlist_hwy
