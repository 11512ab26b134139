// nlist_avx512_mixed state: nlist_avx512's (double state sorted by kind and bucket, one padded
// list per step) plus float copies of what the neighbour walks gather, two to a 64-bit element,
// so one 8-lane gather fetches two values of 8 neighbours.
#pragma once

#include "variants/nlist_avx512/state.hpp"

namespace mps {

struct NlistMixedState : NlistState {
  // Per sorted index k, floats 2k and 2k + 1 (sized for whole groups of 8): (x, y), (z, w),
  // (u, v) and (z, P). Coordinates relative to the domain's corner, rounded once from double as
  // the list build's are (ghosts at +inf); P written by the pressure kernel.
  AlignedVector<float> xy, zw, uv, zp;
  bool walls_packed = false;  // the walls' pairs, written once after their sort (they never move)
  // What no longer mirrors the double state: positions (update2 moved the fluid), velocities
  // (collision changed them), zp (written only by pressure). The kernels that read them
  // refresh them first, so any sequence of kernels sees the state it is given.
  bool positions_stale = true, velocities_stale = true, zp_stale = true;

  NlistMixedState(const Params& prm, const SolverOptions& o) : NlistState(prm, o) { walls_from_fluid_walk = false; }
  void load(const ParticleSet& s) {
    NlistState::load(s);
    walls_packed = false;
    positions_stale = velocities_stale = zp_stale = true;
  }
};

}  // namespace mps
