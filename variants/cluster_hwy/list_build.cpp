// cluster_hwy list build, right after a sort: the clusters (clusters.cpp), then for each fluid
// i-cluster the j-clusters it shares a pair within re + buffer with: the fluid clusters at or
// after it in sorted order (its own row from itself on, the next row, the three rows above:
// each pair of particles once) and the wall clusters of the 9 rows around it, over the buckets
// along x from one before its first to one after its last. A bounding-box distance filters the
// candidates; the 16 pair distances, one j vector per i row, decide (the pruned list: a cluster
// pair is listed only when some pair of it is near). Timed as the list_build phase; the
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
  double pairs = 0, lanes = 0, in_range = 0;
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

// Whether some pair of i-cluster c and j-cluster jc is within radius2 (for c with itself, the
// pairs after each row); if so the lanes a walk evaluates for them and the pairs within re2 go
// into the tally.
HWY_INLINE bool near_pairs(const ClusterHwyState& s, int c, const ICluster& ic, int jc,
                           double radius2, double re2, Tally& tally) {
  const D4 d;
  const V4 r2 = hn::Set(d, radius2), e2 = hn::Set(d, re2);
  const bool self = jc == c;
  bool near = false;
  double lanes = 0, in_range = 0;
  for_each_piece(s, jc, [&](const JPiece& j, V4 xj, V4 yj, V4 zj) HWY_ATTR {
    for (unsigned rows = ic.rows; rows; rows &= rows - 1) {
      const int r = __builtin_ctz(rows);
      const unsigned bits = row_lanes(j, r, self);
      if (!bits) continue;
      const V4 dx = hn::Sub(xj, hn::Set(d, ic.x[r])), dy = hn::Sub(yj, hn::Set(d, ic.y[r])),
               dz = hn::Sub(zj, hn::Set(d, ic.z[r]));
      const V4 d2 = hn::Add(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), hn::Mul(dz, dz));
      const M4 live = mask_of<D4>(bits);
      near = near || !hn::AllFalse(d, hn::And(live, hn::Lt(d2, r2)));
      lanes += static_cast<double>(hn::Lanes(d));
      in_range += static_cast<double>(hn::CountTrue(d, hn::And(live, hn::Lt(d2, e2))));
    }
  });
  if (near) tally.pairs += 1, tally.lanes += lanes, tally.in_range += in_range;
  return near;
}

// The half list of the fluid i-clusters of row r.
void list_row(ClusterHwyState& s, int r, Tally& tally) {
  const Params& p = s.params;
  const double radius2 = s.list_radius2;
  ClusterHwyState::RowList& list = s.row_lists[r];
  const int first = s.row_fluid[r], n = s.row_fluid[r + 1] - first;
  list.j.clear(), list.begin.assign(n + 1, 0), list.walls.assign(n, 0);
  const auto consider = [&](int c, const ICluster& ic, int jc) HWY_ATTR {
    if (box_distance2(s, c, jc) < radius2 && near_pairs(s, c, ic, jc, radius2, p.re2, tally))
      list.j.push_back(jc);
  };
  for (int q = 0; q < n; ++q) {
    const int c = first + q;
    const ICluster ic = i_cluster(s, c);
    const BucketSpan span = bucket_span(s, c);
    list.begin[q] = static_cast<int>(list.j.size());
    // Fluid: its own row from itself, the next row, the three rows above (rows in sorted order).
    constexpr int kForward[5][2] = {{0, 0}, {1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (const auto& [dy, dz] : kForward) {
      const ClusterRange range =
          clusters_over(s, true, r + dz * p.nby + dy, span.lo - 1, span.hi + 1);
      for (int jc = std::max(range.first, dy == 0 && dz == 0 ? c : range.first); jc < range.end;
           ++jc)
        consider(c, ic, jc);
    }
    list.walls[q] = static_cast<int>(list.j.size());
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy) {
        const ClusterRange range =
            clusters_over(s, false, r + dz * p.nby + dy, span.lo - 1, span.hi + 1);
        for (int jc = range.first; jc < range.end; ++jc) consider(c, ic, jc);
      }
  }
  list.begin[n] = static_cast<int>(list.j.size());
}

}  // namespace

void build_cluster_lists_on(ClusterHwyState& s) {
  form_clusters(s, nlist_hwy::prepare_build(s));
  double pairs = 0, lanes = 0, in_range = 0;
  const int rows = static_cast<int>(s.colour_rows.size());
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : pairs, lanes, in_range)
  for (int q = 0; q < rows; ++q) {
    Tally tally;
    list_row(s, s.colour_rows[q], tally);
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
  ++s.list_rebuilds;
  nlist_hwy::sort_by_bucket(s, false);
  build_cluster_lists(s);
}

}  // namespace mps::cluster_hwy
#endif
