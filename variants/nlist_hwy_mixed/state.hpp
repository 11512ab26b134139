// nlist_hwy_mixed state: nlist_hwy's (double state sorted by kind and bucket, one padded list a
// step, the Highway target) plus float copies of what the neighbour walks read, two to a 64-bit
// element, so one 64-bit gather fetches two values of a neighbour.
#pragma once

#include "variants/nlist_hwy/state.hpp"

namespace mps {

struct NlistHwyMixedState : NlistHwyState {
  // Per sorted index k, floats 2k and 2k + 1 (sized for whole groups of 8): (x, y), (z, w),
  // (u, v) and (z, P). Coordinates relative to the domain's corner, rounded once from double as
  // the list build's are; P written by the pressure gradient from the double pressures.
  AlignedVector<float> xy, zw, uv, zp;
  // What of xy, zw, uv no longer mirrors the double state (the walls' pairs are written once,
  // after their sort: they never move), and the order they were written in (a re-sort when the
  // fluid moved past the skin). The kernels that read them refresh them first.
  FloatPairs pairs = FloatPairs::walls_unwritten;
  long packed_at_rebuild = -1;  // list_rebuilds when the pairs were written

  NlistHwyMixedState(const Params& p, const SolverOptions& o) : NlistHwyState(p, o) {}
  void load(const ParticleSet& s) {
    NlistHwyState::load(s);
    pairs = FloatPairs::walls_unwritten;
  }
};

}  // namespace mps
