// cluster_hwy_mixed bucket build: cluster_hwy's (the sort at the first step only); the float
// copies follow the order at the next walk.
#include "variants/cluster_hwy/kernels.hpp"
#include "variants/cluster_hwy_mixed/kernels.hpp"

namespace mps::cluster_hwy_mixed {

void bucket(ClusterHwyMixedState& s) {
  cluster_hwy::bucket(s);
}

}  // namespace mps::cluster_hwy_mixed
