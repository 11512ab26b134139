// nlist_avx512_mixed provisional update (UpPcl1): nlist_avx512's in double (with its sort and
// list build where the fluid now is), then the float pairs for collision and pressure.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"

namespace mps::nlist_avx512_mixed {

void update1(NlistMixedState& s) {
  nlist_avx512::update1(s);
  pack(s);
}

}  // namespace mps::nlist_avx512_mixed
