// cluster_hwy relocate (the table's slot for the layout's per-step set-up): after a sort the
// clusters and their list; afterwards the check of the list against update2's moves.
#include "variants/cluster_hwy/kernels.hpp"

namespace mps::cluster_hwy {

void relocate(ClusterHwyState& s) {
  if (s.phase.coordinates_fresh()) return build_cluster_lists(s);
  ensure_cluster_list(s);
}

}  // namespace mps::cluster_hwy
