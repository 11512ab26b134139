// cluster_hwy bucket build: nlist_hwy's stable counting sort by kind and bucket, at the first
// step only; afterwards the particles stay in their clusters until the list expires, and the
// sort comes with the list's rebuild (ensure_cluster_list).
#include "variants/cluster_hwy/kernels.hpp"
#include "variants/nlist_hwy/kernels.hpp"

namespace mps::cluster_hwy {

void bucket(ClusterHwyState& s) {
  if (s.phase.lists() != NlistPhase::Lists::unlisted) return;
  s.fluid_density_ready = false;
  nlist_hwy::sort_by_bucket(s, false);
}

}  // namespace mps::cluster_hwy
