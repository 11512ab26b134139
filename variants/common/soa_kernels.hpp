// The per-particle loops the SoA layouts' kernels (the soa_avx512 family) share. A State
// is a variants/common/soa_state.hpp SoaArrays with store_pressure(i, P) and mirror(i) (what
// refreshes its copies after particle i moved). Plain C++ with internal linkage: included by
// AVX-512 translation units.
#pragma once

#include "kernels/dry_walls.hpp"
#include "kernels/params.hpp"
#include "kernels/particles.hpp"

namespace mps {
namespace {

// The neighbour kernels' loop (the tuned schedule): body(i) for each fluid particle.
template <class State, class Body>
inline void for_each_soa_fluid_particle(State& s, Body&& body) {
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.type[i] != kFluid) continue;
    body(i);
  }
}

// The updates' loop (UpPcl1, UpPcl2), split evenly: step(i) on each fluid particle, then a = 0,
// a ghost at rest if it left the domain, and the state's copies refreshed.
template <class State, class Step>
inline void update_soa_fluid_particles(State& s, Step&& step) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) {
    if (s.type[i] != kFluid) continue;
    step(i);
    s.ax[i] = s.ay[i] = s.az[i] = 0.0;
    if (outside_domain(p, s.x[i], s.y[i], s.z[i])) {
      s.type[i] = kGhost;
      s.u[i] = s.v[i] = s.w[i] = 0.0;
      s.store_pressure(i, 0.0);
    }
    s.mirror(i);
  }
}

// Collision's two passes in one parallel region: stage(i) stages each fluid particle's new
// velocity in a[], as the textbook does (the tuned schedule); then every staged velocity is
// committed and the state's copies refreshed (split evenly).
template <class State, class Stage>
inline void collide_soa_fluid_particles(State& s, Stage&& stage) {
  const int n = static_cast<int>(s.size());
#pragma omp parallel
  {
#pragma omp for schedule(runtime)
    for (int i = 0; i < n; ++i) {
      if (s.type[i] != kFluid) continue;
      stage(i);
    }
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i)
      if (s.type[i] == kFluid) {
        s.u[i] = s.ax[i], s.v[i] = s.ay[i], s.w[i] = s.az[i];
        s.mirror(i);
      }
  }
}

// Pressure's loop (the tuned schedule): P = pressure(i) for each particle that is not a ghost,
// stored by the state; a dry wall particle (kernels/dry_walls.hpp) gets 0 unwalked.
template <class State, class Pressure>
inline void store_soa_pressures(State& s, Pressure&& pressure) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const auto wet =
      wet_buckets_if_skipping(p, n, s.type.data(), s.x.data(), s.y.data(), s.z.data(), 1);
#pragma omp parallel for schedule(runtime)
  for (int i = 0; i < n; ++i) {
    if (s.type[i] == kGhost) continue;
    if (dry_wall(p, wet, s.type[i], s.x[i], s.y[i], s.z[i])) {
      s.store_pressure(i, 0.0);
      continue;
    }
    s.store_pressure(i, pressure(i));
  }
}

}  // namespace
}  // namespace mps
