// Constants every kernel reads: derived once from a scene (docs/physics.md, "Constants").
#pragma once

#include <array>
#include <vector>

#include "kernels/kernel_table.hpp"
#include "kernels/scene.hpp"

namespace mps {

struct LatticeConstants {
  double n0;       // reference number density, sum of w over the lattice neighbours
  double lambda;   // Laplacian model coefficient, m^2
  int neighbours;  // lattice points with 0 < |r| <= re
};

// Sums over a perfect cubic lattice of spacing l0 with the inclusive test |r|^2 <= re^2.
LatticeConstants lattice_constants(double l0, double re);

struct Params {
  static constexpr int dim = 3;
  double l0, re, re2, rlim, rlim2;
  double min_dist2;  // (kMinSeparation l0)^2: the floor of every pair's squared distance
  double dt, sound_speed, kinematic_viscosity, density;
  std::array<double, 3> gravity;
  double restitution, collision_coefficient;  // COL = 1 + e
  double n0, lambda, A1, A2, A3;
  // Domain box: particles outside it become ghosts.
  std::array<double, 3> domain_min, domain_max;
  // Buckets: cubes of edge bucket_edge with one spare layer on every side.
  double bucket_edge, bucket_edge_inv;
  int nbx, nby, nbz, nbxy, buckets;
  bool viscosity_term, collision_term;  // the scene's switchable terms (Physics)
  bool skip_dry_walls;                  // pressure 0 for walls with no fluid near, not computed
};

// The kernels of one time step for these parameters, in table order: a term the scene
// switches off is absent, so it costs nothing rather than being multiplied by zero.
std::vector<Kernel> step_kernels(const Params& p);

Params make_params(const Scene& scene);

// The same, for a cloud of particles inside an arbitrary box (kernel tests).
Params make_params(const Physics& physics, double l0, double dt, std::array<double, 3> domain_min,
                   std::array<double, 3> domain_max);

}  // namespace mps
