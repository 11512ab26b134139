// cluster_hwy_mixed state: cluster_hwy's (double state in clusters, the half list of cluster
// pairs) plus float copies of what the walks read, one array a quantity, so a j-cluster's values
// are one contiguous float load.
#pragma once

#include "variants/cluster_hwy/state.hpp"

namespace mps {

struct ClusterHwyMixedState : ClusterHwyState {
  // Per sorted index: coordinates relative to the domain's corner, velocities and pressures,
  // rounded once from the double state (sized past the last particle by a vector: the walks
  // load a piece of a cluster whole).
  AlignedVector<float> fx, fy, fz, fu, fv, fw, fp;
  AlignedVector<float> fmin;  // the pressure gradient's Pmin, as floats
  // The list build the floats' order is from (-1: unwritten), and whether the fluid's
  // coordinates in them are the double state's (the moves clear it).
  long floats_built = -1;
  bool float_positions = false;

  ClusterHwyMixedState(const Params& p, const SolverOptions& o) : ClusterHwyState(p, o) {}
  void load(const ParticleSet& s) {
    ClusterHwyState::load(s);
    floats_built = -1;
    float_positions = false;
  }
};

}  // namespace mps
