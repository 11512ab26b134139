// The mixed list variants' float pairs (nlist_avx512_mixed, nlist_hwy_mixed): (x, y), (z, w) and
// (u, v) of the non-ghosts, written from the sorted double state. A State is an NlistState with
// the float arrays xy, zw, uv, zp and their FloatPairs `pairs`. Plain C++ with internal
// linkage: included by AVX-512 and baseline translation units alike.
#pragma once

#include <cstddef>
#include <initializer_list>

#include "variants/nlist_avx512/state.hpp"

namespace mps::nlist_float_pairs {
namespace {

// The pairs of the particles in [lo, hi); coordinates relative to the domain's corner.
template <class State>
inline void pack_range(State& s, int lo, int hi) {
  const double* o = s.params.domain_min.data();
  float *xy = s.xy.data(), *zw = s.zw.data(), *uv = s.uv.data();
#pragma omp parallel for schedule(static)
  for (int k = lo; k < hi; ++k) {
    xy[2 * k] = static_cast<float>(s.x[k] - o[0]),
           xy[2 * k + 1] = static_cast<float>(s.y[k] - o[1]);
    zw[2 * k] = static_cast<float>(s.z[k] - o[2]), zw[2 * k + 1] = static_cast<float>(s.w[k]);
    uv[2 * k] = static_cast<float>(s.u[k]), uv[2 * k + 1] = static_cast<float>(s.v[k]);
  }
}

// The pairs of every non-ghost (the walls' only while unwritten: they never move), in arrays
// sized for whole groups (the walks load pairs a vector at a time); zp is sized alongside.
template <class State>
inline void write_pairs(State& s) {
  const std::size_t floats = 16 * ((s.size() + 7) / 8);
  if (s.xy.size() != floats)
    for (auto* a : {&s.xy, &s.zw, &s.uv, &s.zp}) a->assign(floats, 0.0f);
  if (s.pairs == FloatPairs::walls_unwritten) pack_range(s, 0, s.walls());
  pack_range(s, s.walls(), s.live);  // ghosts are in no list
  // Before the first sort the walls are not yet in place.
  s.pairs = s.phase.walls_sorted() ? FloatPairs::current : FloatPairs::walls_unwritten;
}

}  // namespace
}  // namespace mps::nlist_float_pairs
