// Brute-force references: every neighbour equation over all pairs (no buckets), written with
// Eigen in vector form, independent of the variants' loops; plus test particle clouds.
#pragma once

#include <cstdint>
#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"

namespace mps::reference {

// Indices j != i, not ghosts, with |x_j - x_i|^2 < radius2, ascending.
std::vector<int> neighbours(const ParticleSet& s, int i, double radius2);

// Each applies one kernel of docs/physics.md to the state, in place.
void viscosity(ParticleSet& s, const Params& p);
void update1(ParticleSet& s, const Params& p);
void collision(ParticleSet& s, const Params& p);
void pressure(ParticleSet& s, const Params& p);
void pressure_gradient(ParticleSet& s, const Params& p);
void update2(ParticleSet& s, const Params& p);

// A box of particles for kernel tests: wall layers at the bottom, fluid above, a few ghosts,
// random velocities, accelerations and pressures. jitter = 0 gives a perfect lattice; with
// random = true positions are uniform random with a minimum separation of 0.3 l0 instead.
struct CloudSpec {
  int nx = 10, ny = 8, nz = 9;  // lattice extent
  int wall_layers = 2;
  double jitter = 0.0;  // fraction of l0
  bool random = false;
  double speed = 0.5;  // m/s scale of random velocities
  std::uint64_t seed = 1;
};
struct Cloud {
  Params params;
  ParticleSet state;
};
Cloud make_cloud(const CloudSpec& spec);

}  // namespace mps::reference
