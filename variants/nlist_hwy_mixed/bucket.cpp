// nlist_hwy_mixed bucket build: nlist_hwy's counting sort (walls first, once), then the float
// pairs the neighbour walks gather, rewritten from the sorted double state (the walls' once).
#include "kernels/phase.hpp"
#include "variants/common/nlist_float_pairs.hpp"
#include "variants/nlist_hwy/kernels.hpp"
#include "variants/nlist_hwy_mixed/kernels.hpp"

namespace mps::nlist_hwy_mixed {

void pack(NlistHwyMixedState& s) {
  const Phase phase(Kernel::list_build);  // the lists' float pairs
  nlist_float_pairs::write_pairs(s);
  s.packed_at_rebuild = s.list_rebuilds;
}

void ensure_pairs(NlistHwyMixedState& s, bool velocities) {
  if (pairs_to_write(s.pairs, velocities) || s.packed_at_rebuild != s.list_rebuilds) pack(s);
}

void bucket(NlistHwyMixedState& s) {
  nlist_hwy::bucket(s);
  pack(s);
}

}  // namespace mps::nlist_hwy_mixed
