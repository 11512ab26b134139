// nlist_hwy provisional update (UpPcl1): u += (a + g) dt; x += u dt; a = 0; out-of-domain check
// (in the sort's first pass); the state sorted by bucket and the lists built where the fluid
// now is, so collision, pressure and the gradient need no skin and the next step's viscosity
// sees them moved by update2's a dt^2 only.
#include "variants/nlist_hwy/kernels.hpp"

namespace mps::nlist_hwy {

void update1(NlistHwyState& s) {
  s.phase.moved_by_update1();
  s.fluid_density_ready = false;
  sort_by_bucket(s, true);
  build_lists(s);
  s.phase.listed_by_update1();
}

}  // namespace mps::nlist_hwy
