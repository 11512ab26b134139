// nlist_avx512 provisional update (UpPcl1): u += (a + g) dt; x += u dt; a = 0; out-of-domain
// check (in the sort's first pass); the state sorted by bucket and the lists built where the
// fluid now is.
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512/list_walk.hpp"

namespace mps::nlist_avx512 {

void update1(NlistState& s) {
  s.phase.moved_by_update1();
  s.fluid_density_ready = false;
  // Sorted and listed where collision, pressure and the gradient will see them: those walks need
  // no skin, and the next step's viscosity sees them moved by update2's a dt^2 only.
  // The move is made in the sort's first pass (over every particle before the walls' first sort,
  // over the fluid and the ghosts after it: walls never move).
  sort_by_bucket(s, true);
  build_lists(s);
  s.phase.listed_by_update1();
}

}  // namespace mps::nlist_avx512
