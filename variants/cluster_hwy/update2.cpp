// cluster_hwy correction (UpPcl2): nlist_hwy's, on the same sorted arrays (each fluid particle's
// distance from where the list was built measured as it moves).
#include "variants/cluster_hwy/kernels.hpp"
#include "variants/nlist_hwy/kernels.hpp"

namespace mps::cluster_hwy {

void update2(ClusterHwyState& s) {
  ensure_cluster_list(
      s);  // after update1 with no walk between (scenes without collision run pressure first)
  nlist_hwy::update2(s);
}

}  // namespace mps::cluster_hwy
