// cluster_hwy_mixed: one function per kernel of the table, each dispatched to the solver's
// Highway target; the float copies' upkeep.
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/cluster_hwy_mixed/state.hpp"

namespace mps::cluster_hwy_mixed {

using State = ClusterHwyMixedState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

// What a walk reads besides the coordinates.
enum class Floats { positions, velocities, pressures };
// Rounds to float what the walk about to run reads and the double state changed since: the
// coordinates when the fluid moved or the order changed (the walls' only then: they never
// move), the velocities or the pressures always.
void write_floats(ClusterHwyMixedState& s, Floats also);

}  // namespace mps::cluster_hwy_mixed
