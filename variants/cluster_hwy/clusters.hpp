// cluster_hwy clusters, the parts that are the same on every target (baseline code,
// clusters.cpp): cutting the sorted rows into clusters, their boxes and the rows' colours.
#pragma once

#include <vector>

#include "variants/cluster_hwy/state.hpp"

namespace mps::cluster_hwy {

// Right after a sort: the clusters of every row of buckets (4 consecutive particles of a kind,
// the last of a row fewer), their bounding boxes, the rows holding fluid by colour, the walls'
// dry flags (wet: the wet buckets when the scene skips dry walls, else empty).
void form_clusters(ClusterHwyState& s, const std::vector<unsigned char>& wet);

// The clusters of row r of a kind (walls, or fluid) over buckets bx_lo .. bx_hi of the row:
// [first, end).
struct ClusterRange {
  int first, end;
};
ClusterRange clusters_over(const ClusterHwyState& s, bool fluid, int r, int bx_lo, int bx_hi);

// The first and last bucket along x of fluid cluster c (a cluster never leaves its row).
struct BucketSpan {
  int lo, hi;
};
BucketSpan bucket_span(const ClusterHwyState& s, int c);

}  // namespace mps::cluster_hwy
