// nlist_avx512_mixed correction (UpPcl2): nlist_avx512's in double; the float pairs are
// refreshed by the next kernel that reads them (the next bucket build, or pressure_output).
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"

namespace mps::nlist_avx512_mixed {

void update2(NlistMixedState& s) {
  nlist_avx512::update2(s);
  s.pairs = positions_changed(s.pairs);
}

}  // namespace mps::nlist_avx512_mixed
