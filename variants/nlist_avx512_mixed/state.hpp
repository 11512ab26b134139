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
  // What of xy, zw, uv no longer mirrors the double state (the walls' pairs are written once,
  // after their sort: they never move). The kernels that read them refresh them first.
  FloatPairs pairs = FloatPairs::walls_unwritten;
  // zp, written only by pressure, is stale after any pack: a cache of pressure's output, apart
  // from the pairs (the pressure gradient rewrites it only when pressure did not).
  bool zp_stale = true;

  NlistMixedState(const Params& prm, const SolverOptions& o) : NlistState(prm, o) {
    walls_from_fluid_walk = false;
  }
  void load(const ParticleSet& s) {
    NlistState::load(s);
    pairs = FloatPairs::walls_unwritten;
    zp_stale = true;
  }
};

}  // namespace mps
