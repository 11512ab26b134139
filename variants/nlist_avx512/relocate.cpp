// nlist_avx512 relocate (the table's slot for the layout's per-step set-up): at the first step
// the lists' full build; in a run update1 has built them where the fluid moved to, and only
// update2's moves are checked against the skin (ensure_list, partial_relist.cpp).
#include "variants/nlist_avx512/kernels.hpp"

namespace mps::nlist_avx512 {

void relocate(NlistState& s) {
  if (!s.phase.set_up_by_update1()) return build_list(s, true);
  s.phase.set_up_taken();
  ensure_list(s);  // update2 moved the fluid by a dt^2 since
}

}  // namespace mps::nlist_avx512
