// nlist_hwy_mixed list build: nlist_hwy's (float coordinates, padded lists of 8); the lists are
// the same, only the walks over them change.
#include "variants/nlist_hwy/kernels.hpp"
#include "variants/nlist_hwy_mixed/kernels.hpp"

namespace mps::nlist_hwy_mixed {

void relocate(NlistHwyMixedState& s) { nlist_hwy::relocate(s); }

}  // namespace mps::nlist_hwy_mixed
