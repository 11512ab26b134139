// cluster_hwy_mixed provisional update (UpPcl1): cluster_hwy's in double, in place; the float
// coordinates are rewritten by the next walk.
#include "variants/cluster_hwy/kernels.hpp"
#include "variants/cluster_hwy_mixed/kernels.hpp"

namespace mps::cluster_hwy_mixed {

void update1(ClusterHwyMixedState& s) {
  cluster_hwy::update1(s);
  s.float_positions = false;
}

}  // namespace mps::cluster_hwy_mixed
