// cluster_hwy: one function per kernel of the table, each dispatched to the solver's Highway
// target; the cluster-pair list build and its check, dispatched alike.
#pragma once

#include "kernels/kernel_table.hpp"
#include "variants/cluster_hwy/state.hpp"

namespace mps::cluster_hwy {

using State = ClusterHwyState;
MPS_KERNELS(MPS_DECLARE_KERNEL)

// The clusters and the half list of cluster pairs where the particles are now (right after a
// sort), timed as the list_build phase.
void build_cluster_lists(ClusterHwyState& s);
// After a move: keeps the list while every particle has moved less than half the buffer since
// the build, else sorts and builds anew.
void ensure_cluster_list(ClusterHwyState& s);

}  // namespace mps::cluster_hwy
