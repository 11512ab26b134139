// nlist_hwy_mixed correction (UpPcl2): nlist_hwy's in double; the float pairs are refreshed by
// the next kernel that reads them.
#include "variants/nlist_hwy/kernels.hpp"
#include "variants/nlist_hwy_mixed/kernels.hpp"

namespace mps::nlist_hwy_mixed {

void update2(NlistHwyMixedState& s) {
  nlist_hwy::update2(s);
  s.pairs = positions_changed(s.pairs);
}

}  // namespace mps::nlist_hwy_mixed
