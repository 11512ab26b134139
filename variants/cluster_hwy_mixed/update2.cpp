// cluster_hwy_mixed correction (UpPcl2): cluster_hwy's in double; the float coordinates are
// rewritten by the next walk.
#include "variants/cluster_hwy/kernels.hpp"
#include "variants/cluster_hwy_mixed/kernels.hpp"

namespace mps::cluster_hwy_mixed {

void update2(ClusterHwyMixedState& s) {
  cluster_hwy::update2(s);
  s.float_positions = false;
}

}  // namespace mps::cluster_hwy_mixed
