// cluster_hwy list build, right after a sort: the clusters (clusters.cpp), then for each fluid
// particle (a row of its i-cluster) the j-clusters it has a pair within re + buffer with: the
// fluid clusters at or after its own in sorted order (its own row of buckets from its own
// cluster on, the next row, the three rows above: each pair of particles once) and the wall
// clusters of the 9 rows around it, over the buckets along x from one before its cluster's
// first to one after its last. The distance to a cluster's bounding box filters the candidates;
// the 4 pair distances, one j vector, decide (the list pruned per i row: a cluster pair keeps
// only the rows that meet it). Timed as the list_build phase; the
// check of the list after a move rides along.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "variants/cluster_hwy/list_build.cpp"
#include "variants/nlist_hwy/list_build.hpp"

#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <algorithm>

#include "variants/cluster_hwy/clusters.hpp"
#include "variants/cluster_hwy/lanes-inl.h"

HWY_BEFORE_NAMESPACE();
namespace mps::cluster_hwy::HWY_NAMESPACE {
namespace {

struct Tally {
  double pairs = 0, lanes = 0, in_range = 0;  // listed (i, j-cluster) rows, their lanes
};

// The squared distance between the bounding boxes of clusters a and b.
HWY_INLINE double box_distance2(const ClusterHwyState& s, int a, int b) {
  const auto& p = s.box[a];
  const auto& q = s.box[b];
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double gap = std::max({0.0, q[k] - p[3 + k], p[k] - q[3 + k]});
    d2 += gap * gap;
  }
  return d2;
}

// The rows of i-cluster c (as bits) with a pair within radius2 of j-cluster jc (with c itself,
// the pairs after each row); the lanes a walk evaluates for those rows and their pairs within re2
// go into the tally.
HWY_INLINE unsigned near_rows(const ClusterHwyState& s, int c, int jc, double radius2, double re2,
                              Tally& tally) {
  const D4 d;
  const V4 r2 = hn::Set(d, radius2), e2 = hn::Set(d, re2);
  const int first = s.cluster_first[c], count = s.cluster_count[c];
  const bool self = jc == c;
  unsigned rows = 0;
  for_each_piece(s, jc, [&](const JPiece& j) HWY_ATTR {
    const V4 xj = load_piece(j, s.x.data()), yj = load_piece(j, s.y.data()),
             zj = load_piece(j, s.z.data());
    for (int r = 0; r < count; ++r) {
      const unsigned bits = row_lanes(j, r, self);
      if (!bits) continue;
      const int k = first + r;
      const V4 dx = hn::Sub(xj, hn::Set(d, s.x[k])), dy = hn::Sub(yj, hn::Set(d, s.y[k])),
               dz = hn::Sub(zj, hn::Set(d, s.z[k]));
      const V4 d2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
      const M4 live = mask_of<D4>(bits);
      // No branch on the test: about half the rows are near, unpredictably.
      const unsigned near = !hn::AllFalse(d, hn::And(live, hn::Lt(d2, r2)));
      rows |= near << r;
      tally.lanes += static_cast<double>(near * hn::Lanes(d));
      tally.in_range += static_cast<double>(hn::CountTrue(d, hn::And(live, hn::Lt(d2, e2))));
    }
  });
  return rows;
}

// The half list of the fluid i particles of row `row` of buckets: entry kM q + r for row r of
// its q-th fluid cluster (empty for rows past the cluster).
// A thread's scratch for list_row: the j-clusters near a cluster's box, then each row's.
struct RowScratch {
  std::vector<int> fluid_near, walls_near, rows[kM];
};

void list_row(ClusterHwyState& s, int row, Tally& tally, RowScratch& scratch) {
  const Params& p = s.params;
  const double radius2 = s.list_radius2;
  ClusterHwyState::RowList& list = s.row_lists[row];
  const int first = s.row_fluid[row], n = s.row_fluid[row + 1] - first;
  list.j.clear(), list.begin.assign(kM * n + 1, 0), list.walls.assign(kM * n, 0);
  std::vector<int>&fluid_near = scratch.fluid_near, &walls_near = scratch.walls_near;
  std::vector<int>(&rows)[kM] = scratch.rows;
  for (int q = 0; q < n; ++q) {
    const int c = first + q;
    const BucketSpan span = bucket_span(s, c);
    fluid_near.clear(), walls_near.clear();
    // Fluid: its own row of buckets from its own cluster, the next row, the three rows above
    // (rows in sorted order). Walls: the 9 rows around it.
    constexpr int kForward[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (const auto& [dy, dz] : kForward) {
      const ClusterRange range =
          clusters_over(s, true, row + dz * p.nby + dy, span.lo - 1, span.hi + 1);
      for (int jc = std::max(range.first, dy == 0 && dz == 0 ? c : range.first); jc < range.end;
           ++jc)
        if (box_distance2(s, c, jc) < radius2) fluid_near.push_back(jc);
    }
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const ClusterRange range =
            clusters_over(s, false, row + dz * p.nby + dy, span.lo - 1, span.hi + 1);
        for (int jc = range.first; jc < range.end; ++jc)
          if (box_distance2(s, c, jc) < radius2) walls_near.push_back(jc);
      }
    // Each j-cluster near the box once for the cluster's rows, then each row's list.
    for (auto& r : rows) r.clear();
    int fluid_rows[kM] = {0};
    for (const std::vector<int>* near : {&fluid_near, &walls_near}) {
      for (int jc : *near)
        for (unsigned bits = near_rows(s, c, jc, radius2, p.re2, tally); bits; bits &= bits - 1)
          rows[__builtin_ctz(bits)].push_back(jc);
      if (near == &fluid_near)
        for (int r = 0; r < kM; ++r) fluid_rows[r] = static_cast<int>(rows[r].size());
    }
    for (int r = 0; r < kM; ++r) {
      const int e = kM * q + r;
      list.begin[e] = static_cast<int>(list.j.size());
      list.walls[e] = list.begin[e] + fluid_rows[r];
      list.j.insert(list.j.end(), rows[r].begin(), rows[r].end());
      tally.pairs += static_cast<double>(rows[r].size());
    }
  }
  list.begin[kM * n] = static_cast<int>(list.j.size());
}

}  // namespace

void build_cluster_lists_on(ClusterHwyState& s) {
  form_clusters(s, nlist_hwy::prepare_build(s));
  double pairs = 0, lanes = 0, in_range = 0;
  const int rows = static_cast<int>(s.colour_rows.size());
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : pairs, lanes, in_range)
  for (int q = 0; q < rows; ++q) {
    Tally tally;
    thread_local RowScratch scratch;
    list_row(s, s.colour_rows[q], tally, scratch);
    pairs += tally.pairs, lanes += tally.lanes, in_range += tally.in_range;
  }
  s.listed_cluster_pairs += pairs, s.listed_lanes += lanes, s.listed_in_range += in_range;
  s.phase.lists_built();
  ++s.list_builds;
}

}  // namespace mps::cluster_hwy::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include "kernels/phase.hpp"
#include "variants/common/nlist_moves.hpp"
#include "variants/nlist_hwy/kernels.hpp"
namespace mps::cluster_hwy {

HWY_EXPORT(build_cluster_lists_on);
void build_cluster_lists(ClusterHwyState& s) {
  const Phase phase(Kernel::list_build);
  HWY_DISPATCH_TABLE(build_cluster_lists_on)[s.dispatch](s);
}

void ensure_cluster_list(ClusterHwyState& s) {
  if (!s.phase.lists_moved()) return;
  const Phase phase(Kernel::list_build);  // the move check is the list's upkeep
  const double worst = s.phase.moves_measured() ? s.worst_move : nlist_moves::largest_move(s);
  // A pair missing from the list was at least re + buffer apart at the build; it can be inside
  // re now only if d_i + d_j > buffer: the list is complete while 2 max d < buffer.
  if (2.0 * worst < s.skin) {
    ++s.steps_checked;
    return s.phase.lists_checked();
  }
  nlist_hwy::sort_by_bucket(s, false);
  build_cluster_lists(s);
}

}  // namespace mps::cluster_hwy
#endif
