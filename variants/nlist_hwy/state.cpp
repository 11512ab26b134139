// nlist_hwy state: the target chosen when a solver is made (baseline code).
#include "variants/nlist_hwy/state.hpp"

#include "variants/common/hwy_targets.hpp"

namespace mps {

NlistHwyState::NlistHwyState(const Params& p, const SolverOptions& o) : NlistState(p, o) {
  const HwyTarget t = choose_hwy_target(o.isa);
  target = t.bit;
  dispatch = hwy_dispatch_index(t.bit);
}

}  // namespace mps
