// cluster_hwy_mixed relocate: cluster_hwy's (the clusters and their list after a sort, else the
// list's check against the moves).
#include "variants/cluster_hwy/kernels.hpp"
#include "variants/cluster_hwy_mixed/kernels.hpp"

namespace mps::cluster_hwy_mixed {

void relocate(ClusterHwyMixedState& s) {
  cluster_hwy::relocate(s);
}

}  // namespace mps::cluster_hwy_mixed
