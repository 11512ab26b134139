// nlist_avx512_mixed bucket build: nlist_avx512's parallel counting sort (walls first, once),
// then the float pairs the neighbour walks gather, rewritten from the sorted double state
// (the walls' once).
#include "kernels/phase.hpp"
#include "variants/common/nlist_float_pairs.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"

namespace mps::nlist_avx512_mixed {

void pack(NlistMixedState& s) {
  const Phase phase(Kernel::list_build);  // the lists' float pairs
  nlist_float_pairs::write_pairs(s);
  s.zp_stale = true;
}

void ensure_pairs(NlistMixedState& s, bool velocities) {
  if (pairs_to_write(s.pairs, velocities)) pack(s);
}

void bucket(NlistMixedState& s) {
  nlist_avx512::bucket(s);
  pack(s);
}

}  // namespace mps::nlist_avx512_mixed
