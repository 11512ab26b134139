// The per-particle loops the AoSoA layouts' kernels (the aosoa_avx512 family) share
// whatever their lane count and element type; those that write keep the slots a mirror of the
// AoS arrays. A State is a variants/common/aosoa_state.hpp AosoaSlots with
// block_coordinate(x, bucket, axis).
// Plain C++ with internal linkage: included by AVX-512 translation units.
#pragma once

#include <cstddef>
#include <type_traits>

#include "kernels/dry_walls.hpp"
#include "kernels/params.hpp"
#include "kernels/particles.hpp"

namespace mps {
namespace {

// Mirror particle i's position and velocity (and a departure) into its slot.
template <class State>
inline void mirror(State& s, int i) {
  using T = typename std::decay_t<decltype(s.block_pos)>::value_type;
  constexpr int L = State::kLanes;
  const long g = s.slot_of[i];
  const int b = s.particle_bucket[i];
  const std::size_t off = State::block_offset(g);
  for (int k = 0; k < 3; ++k) {
    s.block_pos[off + L * k] = s.block_coordinate(s.p.pos[3 * i + k], b, k);
    s.block_vel[off + L * k] = static_cast<T>(s.p.vel[3 * i + k]);
  }
  if (s.p.type[i] == kGhost) s.slot_index[g] = State::kLeft;
}

// The neighbour kernels' loop (the tuned schedule): body(i) for each fluid particle.
template <class State, class Body>
inline void for_each_fluid_particle(State& s, Body&& body) {
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] != kFluid) continue;
    body(i);
  }
}

// The updates' loop (UpPcl1, UpPcl2), split evenly: step(x, u, a) on each fluid particle's AoS
// triples, then a = 0, a ghost at rest if it left the domain, and the slot mirrors the result.
template <class State, class Step>
inline void update_fluid_particles(State& s, Step&& step) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] != kFluid) continue;
    double *x = &s.p.pos[3 * i], *u = &s.p.vel[3 * i], *a = &s.p.acc[3 * i];
    step(x, u, a);
    for (int k = 0; k < 3; ++k) a[k] = 0.0;
    if (outside_domain(p, x[0], x[1], x[2])) {
      s.p.type[i] = kGhost;
      s.p.prs[i] = u[0] = u[1] = u[2] = 0.0;
    }
    mirror(s, i);
  }
}

// Collision's two passes in one parallel region: stage(i, xi, ui) stages each fluid particle's
// new velocity in acc, as the textbook does (the tuned schedule); then every staged velocity is
// committed to the AoS arrays and the slot (split evenly).
template <class State, class Stage>
inline void collide_fluid_particles(State& s, Stage&& stage) {
  const int n = static_cast<int>(s.size());
#pragma omp parallel
  {
#pragma omp for schedule(runtime)
    for (int i = 0; i < n; ++i) {
      if (s.p.type[i] != kFluid) continue;
      const double* xi = &s.p.pos[3 * i];
      const double* ui = &s.p.vel[3 * i];
      stage(i, xi, ui);
    }
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      if (s.p.type[i] != kFluid) continue;
      for (int k = 0; k < 3; ++k) s.p.vel[3 * i + k] = s.p.acc[3 * i + k];
      mirror(s, i);
    }
  }
}

// Pressure's loop (the tuned schedule): P = pressure(i) for each particle that is not a ghost,
// kept in the AoS array and the slot; a dry wall particle (kernels/dry_walls.hpp) gets 0 unwalked.
template <class State, class Pressure>
inline void store_pressures(State& s, Pressure&& pressure) {
  using T = typename std::decay_t<decltype(s.block_prs)>::value_type;
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const double* x = s.p.pos.data();
  const auto wet = wet_buckets_if_skipping(p, n, s.p.type.data(), x, x + 1, x + 2, 3);
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.p.type[i] == kGhost) continue;
    if (dry_wall(p, wet, s.p.type[i], x[3 * i], x[3 * i + 1], x[3 * i + 2])) {
      s.p.prs[i] = s.block_prs[s.slot_of[i]] = T(0);
      continue;
    }
    s.p.prs[i] = pressure(i);
    s.block_prs[s.slot_of[i]] = static_cast<T>(s.p.prs[i]);
  }
}

}  // namespace
}  // namespace mps
