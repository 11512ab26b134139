// nlist_hwy_mixed provisional update (UpPcl1): nlist_hwy's in double (with its sort and list
// build where the fluid now is), then the float pairs for collision, pressure and the gradient.
#include "variants/nlist_hwy/kernels.hpp"
#include "variants/nlist_hwy_mixed/kernels.hpp"

namespace mps::nlist_hwy_mixed {

void update1(NlistHwyMixedState& s) {
  nlist_hwy::update1(s);
  pack(s);
}

}  // namespace mps::nlist_hwy_mixed
