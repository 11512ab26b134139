// nlist_hwy relocate (the table's slot for the layout's per-step set-up): at the first step the
// lists' full build; in a run update1 has built them where the fluid moved to, and only
// update2's moves are checked against the skin: a list that can have missed a pair (a
// particle moved skin / 2) makes a new sort and build.
#include "kernels/phase.hpp"
#include "variants/common/nlist_moves.hpp"
#include "variants/nlist_hwy/kernels.hpp"
#include "variants/nlist_hwy/list_build.hpp"

namespace mps::nlist_hwy {

void relocate(NlistHwyState& s) {
  if (!s.phase.set_up_by_update1()) return build_lists(s);
  s.phase.set_up_taken();
  ensure_list(s);  // update2 moved the fluid by a dt^2 since
}

void ensure_list(NlistHwyState& s) {
  if (!s.phase.lists_moved()) return;
  const Phase phase(Kernel::list_build);  // the move check is the lists' upkeep
  const double worst = s.phase.moves_measured() ? s.worst_move : nlist_moves::largest_move(s);
  // A pair missing from i's list was at least re + skin apart at the build; it can be inside re
  // now only if d_i + d_j > skin: every list is complete while 2 max d < skin.
  if (2.0 * worst < s.skin) return s.phase.lists_checked();
  ++s.list_rebuilds;
  sort_by_bucket(s, false);
  build_lists(s);
}

}  // namespace mps::nlist_hwy
