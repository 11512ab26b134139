// Brute-force all-pairs kernels in Eigen vector form, and random/lattice test clouds.
#include "kernels/reference.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <random>

namespace mps::reference {

namespace {
using Vec = Eigen::Vector3d;
Eigen::Map<Vec> at(std::vector<double>& v, int i) {
  return Eigen::Map<Vec>(&v[3 * i]);
}
Eigen::Map<const Vec> at(const std::vector<double>& v, int i) {
  return Eigen::Map<const Vec>(&v[3 * i]);
}
int size(const ParticleSet& s) {
  return static_cast<int>(s.size());
}
double w(double r, double re) {
  return re / r - 1.0;
}
// The separation floor of kernels/pair_interactions.hpp: |d|^2, never below min_dist2.
double r2_of(const Vec& d, const Params& p) {
  return std::max(d.squaredNorm(), p.min_dist2);
}

void ghost_if_outside(ParticleSet& s, const Params& p, int i) {
  Vec x = at(s.pos, i);
  for (int a = 0; a < 3; ++a)
    if (x[a] < p.domain_min[a] || x[a] > p.domain_max[a]) {
      s.type[i] = kGhost;
      s.prs[i] = 0.0;
      at(s.vel, i).setZero();
      return;
    }
}
}  // namespace

std::vector<int> neighbours(const ParticleSet& s, int i, double radius2) {
  std::vector<int> out;
  for (int j = 0; j < size(s); ++j)
    if (j != i && s.type[j] != kGhost && (at(s.pos, j) - at(s.pos, i)).squaredNorm() < radius2)
      out.push_back(j);
  return out;
}

void viscosity(ParticleSet& s, const Params& p) {
  for (int i = 0; i < size(s); ++i) {
    if (s.type[i] != kFluid) continue;
    Vec sum = Vec::Zero();
    for (int j : neighbours(s, i, p.re2))
      sum +=
          (at(s.vel, j) - at(s.vel, i)) * w(std::sqrt(r2_of(at(s.pos, j) - at(s.pos, i), p)), p.re);
    at(s.acc, i) = p.A1 * sum;
  }
}

void update1(ParticleSet& s, const Params& p) {
  const Vec g(p.gravity[0], p.gravity[1], p.gravity[2]);
  for (int i = 0; i < size(s); ++i) {
    if (s.type[i] != kFluid) continue;
    at(s.vel, i) += (at(s.acc, i) + g) * p.dt;
    at(s.pos, i) += at(s.vel, i) * p.dt;
    at(s.acc, i).setZero();
    ghost_if_outside(s, p, i);
  }
}

void collision(ParticleSet& s, const Params& p) {
  std::vector<double> updated = s.vel;
  const double mi = p.density, mj = p.density;
  for (int i = 0; i < size(s); ++i) {
    if (s.type[i] != kFluid) continue;
    Vec u = at(s.vel, i);
    for (int j : neighbours(s, i, p.rlim2)) {
      Vec d = at(s.pos, j) - at(s.pos, i);
      double f = (at(s.vel, i) - at(s.vel, j)).dot(d);
      if (f > 0) u -= d * (f * (1.0 + p.restitution) * mj / ((mi + mj) * r2_of(d, p)));
    }
    at(updated, i) = u;
  }
  for (int i = 0; i < size(s); ++i)
    if (s.type[i] == kFluid) at(s.vel, i) = at(updated, i);
}

void pressure(ParticleSet& s, const Params& p) {
  for (int i = 0; i < size(s); ++i) {
    if (s.type[i] == kGhost) continue;
    double n = 0.0;
    for (int j : neighbours(s, i, p.re2))
      n += w(std::sqrt(r2_of(at(s.pos, j) - at(s.pos, i), p)), p.re);
    s.prs[i] = n > p.n0 ? p.density * p.A2 * (n - p.n0) : 0.0;
  }
}

void pressure_gradient(ParticleSet& s, const Params& p) {
  for (int i = 0; i < size(s); ++i) {
    if (s.type[i] != kFluid) continue;
    const std::vector<int> nb = neighbours(s, i, p.re2);
    double pmin = s.prs[i];
    for (int j : nb) pmin = std::min(pmin, s.prs[j]);
    Vec sum = Vec::Zero();
    for (int j : nb) {
      Vec d = at(s.pos, j) - at(s.pos, i);
      double r2 = r2_of(d, p);
      sum += d * ((s.prs[j] - pmin) * w(std::sqrt(r2), p.re) / r2);
    }
    at(s.acc, i) = (p.A3 / p.density) * sum;
  }
}

void update2(ParticleSet& s, const Params& p) {
  for (int i = 0; i < size(s); ++i) {
    if (s.type[i] != kFluid) continue;
    at(s.vel, i) += at(s.acc, i) * p.dt;
    at(s.pos, i) += at(s.acc, i) * (p.dt * p.dt);
    at(s.acc, i).setZero();
    ghost_if_outside(s, p, i);
  }
}

Cloud make_cloud(const CloudSpec& c) {
  const double l0 = 0.02;
  Physics ph;
  std::mt19937_64 rng(c.seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  // A random vector, its components drawn z, y, x: C++ leaves the order of a call's arguments
  // open (gcc takes Vec(uni(rng), uni(rng), uni(rng)) right to left on x86-64, left to right on
  // aarch64), so it is written out, in x86-64's order, for the same clouds everywhere.
  auto random_vec = [&] {
    const double z = uni(rng), y = uni(rng), x = uni(rng);
    return Vec(x, y, z);
  };
  const Vec extent(c.nx * l0, c.ny * l0, c.nz * l0);
  // A margin of 2 l0 around the cloud; particles near the top edge can leave the domain.
  Cloud cloud;
  cloud.params = make_params(ph, l0, 5e-4, {-2 * l0, -2 * l0, -2 * l0},
                             {extent[0] + 2 * l0, extent[1] + 2 * l0, extent[2] + 0.5 * l0});
  ParticleSet& s = cloud.state;
  std::vector<Vec> points;
  if (c.random) {
    const int target = c.nx * c.ny * c.nz;
    const double min_sep2 = (0.3 * l0) * (0.3 * l0);
    for (int tries = 0; static_cast<int>(points.size()) < target && tries < 200 * target; ++tries) {
      Vec x = (random_vec() + Vec::Ones()).cwiseProduct(extent) * 0.5;
      bool ok = std::all_of(points.begin(), points.end(),
                            [&](const Vec& q) { return (q - x).squaredNorm() >= min_sep2; });
      if (ok) points.push_back(x);
    }
  } else {
    for (int iz = 0; iz < c.nz; ++iz)
      for (int iy = 0; iy < c.ny; ++iy)
        for (int ix = 0; ix < c.nx; ++ix)
          points.push_back(l0 * Vec(ix, iy, iz) + c.jitter * l0 * random_vec());
  }
  const int n = static_cast<int>(points.size());
  s.resize(n);
  for (int i = 0; i < n; ++i) {
    at(s.pos, i) = points[i];
    const bool wall = points[i][2] < c.wall_layers * l0 - 0.5 * l0;
    s.type[i] = wall ? kWall : kFluid;
    if (i % 97 == 13) s.type[i] = kGhost;  // a few ghosts, which every kernel must skip
    if (s.type[i] == kFluid) at(s.vel, i) = c.speed * random_vec();
    // Walls and ghosts get an acceleration too, so an update that moved them would show.
    at(s.acc, i) = 5.0 * random_vec();
    if (s.type[i] != kGhost) s.prs[i] = 2000.0 * (1.0 + uni(rng));
  }
  // Two fluid particles near the top that leave the domain: a fast one in update1 (x += u dt),
  // a strongly accelerated one at rest in update2 (x += a dt^2) as well.
  std::vector<int> top;
  for (int i = n - 1; i >= 0 && top.size() < 2; --i)
    if (s.type[i] == kFluid) top.push_back(i);
  const double top_z = cloud.params.domain_max[2];
  if (top.size() == 2) {
    at(s.pos, top[0])[2] = top_z - 0.05 * l0;
    at(s.vel, top[0]) = Vec(0, 0, 5.0);
    at(s.pos, top[1])[2] = top_z - 0.01 * l0;
    at(s.vel, top[1]).setZero();
    at(s.acc, top[1]) = Vec(0, 0, 1000.0);
  }
  return cloud;
}

}  // namespace mps::reference
