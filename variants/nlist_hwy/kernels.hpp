// nlist_hwy: one function per kernel of the table, each dispatched to the solver's Highway
// target; the sort and the list build that update1 runs, dispatched alike.
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/nlist_hwy/state.hpp"

namespace mps::nlist_hwy {

// The table's kernels (variant.cpp's kernel table names those it has code for).
using State = NlistHwyState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

// The stable counting sort by (kind, bucket); with move_fluid its first pass makes update1's
// move first. build_lists: the padded lists where the particles are now (right after a sort).
void sort_by_bucket(NlistHwyState& s, bool move_fluid);
void build_lists(NlistHwyState& s);
// Re-sorts and rebuilds when some particle has moved skin / 2 or more since the lists were built.
void ensure_list(NlistHwyState& s);

}  // namespace mps::nlist_hwy
