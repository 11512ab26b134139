// Lattice sums (n0, lambda), the model coefficients A1..A3, the domain box and bucket grid.
#include "kernels/params.hpp"

#include <cmath>

#include "kernels/pair_interactions.hpp"
#include "kernels/particles.hpp"

namespace mps {

LatticeConstants lattice_constants(double l0, double re) {
  const double re2 = re * re;
  const int reach = static_cast<int>(std::ceil(re / l0)) + 1;  // -4..4 for re = 2.1 l0
  double n0 = 0.0, lambda_sum = 0.0;
  int count = 0;
  for (int ix = -reach; ix <= reach; ++ix)
    for (int iy = -reach; iy <= reach; ++iy)
      for (int iz = -reach; iz <= reach; ++iz) {
        double x = l0 * ix, y = l0 * iy, z = l0 * iz;
        double dist2 = x * x + y * y + z * z;
        if (dist2 == 0.0 || dist2 > re2) continue;
        double w = weight(std::sqrt(dist2), re);
        n0 += w;
        lambda_sum += dist2 * w;
        ++count;
      }
  return {n0, lambda_sum / n0, count};
}

Params make_params(const Physics& ph, double l0, double dt, std::array<double, 3> lo,
                   std::array<double, 3> hi) {
  Params p{};
  p.l0 = l0;
  p.re = ph.radius_ratio * l0;
  p.re2 = p.re * p.re;
  p.rlim = ph.collision_ratio * l0;
  p.rlim2 = p.rlim * p.rlim;
  p.min_dist2 = (kMinSeparation * l0) * (kMinSeparation * l0);
  p.dt = dt;
  p.sound_speed = ph.sound_speed;
  p.kinematic_viscosity = ph.kinematic_viscosity;
  p.density = ph.density;
  p.gravity = ph.gravity;
  p.restitution = ph.restitution;
  p.collision_coefficient = 1.0 + ph.restitution;
  LatticeConstants lc = lattice_constants(l0, p.re);
  p.n0 = lc.n0;
  p.lambda = lc.lambda;
  p.A1 = 2.0 * p.kinematic_viscosity * Params::dim / p.n0 / p.lambda;
  p.A2 = p.sound_speed * p.sound_speed / p.n0;
  p.A3 = -Params::dim / p.n0;
  p.domain_min = lo;
  p.domain_max = hi;
  p.bucket_edge = p.re * (1.0 + ph.bucket_margin);
  p.bucket_edge_inv = 1.0 / p.bucket_edge;
  p.nbx = static_cast<int>((hi[0] - lo[0]) * p.bucket_edge_inv) + 3;
  p.nby = static_cast<int>((hi[1] - lo[1]) * p.bucket_edge_inv) + 3;
  p.nbz = static_cast<int>((hi[2] - lo[2]) * p.bucket_edge_inv) + 3;
  p.nbxy = p.nbx * p.nby;
  p.buckets = p.nbxy * p.nbz;
  p.viscosity_term = ph.viscosity_term;
  p.collision_term = ph.collision_term;
  p.skip_dry_walls = ph.skip_dry_walls;
  return p;
}

std::vector<Kernel> step_kernels(const Params& p) {
  std::vector<Kernel> out;
  for (Kernel k : kStepKernels)
    if ((k != Kernel::viscosity || p.viscosity_term) &&
        (k != Kernel::collision || p.collision_term))
      out.push_back(k);
  return out;
}

Params make_params(const Scene& s) {
  check_scene_size(s);  // the bucket grid below must fit an int
  const double l0 = s.spacing;
  const double margin = s.wall_layers * l0;
  std::array<double, 3> lo{-margin, -margin, -margin};
  std::array<double, 3> hi{s.tank[0] + margin, s.tank[1] + margin,
                           s.tank[2] + s.headroom_layers * l0};
  if (s.closed_top) hi[2] = std::max(hi[2], s.tank[2] + margin);
  for (int a = 0; a < 3; ++a) lo[a] += s.origin[a], hi[a] += s.origin[a];
  return make_params(s.physics, l0, s.dt, lo, hi);
}

}  // namespace mps
