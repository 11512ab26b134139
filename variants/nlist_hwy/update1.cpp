// nlist_hwy provisional update (UpPcl1): u += (a + g) dt; x += u dt; a = 0; out-of-domain check
// (in the sort's first pass); the state sorted by bucket and the lists built where the fluid
// now is (nlist_sort.hpp, move_sort_and_list).
#include "variants/common/nlist_sort.hpp"
#include "variants/nlist_hwy/kernels.hpp"

namespace mps::nlist_hwy {

void update1(NlistHwyState& s) {
  nlist_sort::move_sort_and_list(
      s, [&] { sort_by_bucket(s, true); }, [&] { build_lists(s); });
}

}  // namespace mps::nlist_hwy
