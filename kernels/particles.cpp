// Particle generation on the integer lattice, and state utilities.
#include "kernels/particles.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

namespace mps {

void ParticleSet::resize(std::size_t n) {
  pos.assign(3 * n, 0.0);
  vel.assign(3 * n, 0.0);
  acc.assign(3 * n, 0.0);
  prs.assign(n, 0.0);
  type.assign(n, kGhost);
}

std::size_t ParticleSet::count(int t) const {
  return static_cast<std::size_t>(std::count(type.begin(), type.end(), t));
}

namespace {
// Lattice index range [lo, hi] of interior cells (offset by the wall layers) inside a box.
struct IndexRange {
  int lo[3], hi[3];
};
IndexRange lattice_range(const Box& b, double l0, int layers) {
  IndexRange r{};
  for (int a = 0; a < 3; ++a) {
    r.lo[a] = layers + static_cast<int>(std::ceil(b.min[a] / l0 - 1e-9));
    r.hi[a] = layers + static_cast<int>(std::floor(b.max[a] / l0 + 1e-9));
  }
  return r;
}
}  // namespace

ParticleSet generate_particles(const Scene& s) {
  const double l0 = s.spacing;
  const int layers = s.wall_layers;
  const std::array<int, 3> n = s.cells();
  const int nx = n[0] + 2 * layers, ny = n[1] + 2 * layers, nz = n[2] + 2 * layers;
  std::vector<IndexRange> columns;
  for (const Box& b : s.columns) columns.push_back(lattice_range(b, l0, layers));

  ParticleSet p;
  for (int iz = 0; iz < nz; ++iz)
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) {
        int type = kGhost;
        bool wall = ix < layers || ix >= n[0] + layers || iy < layers ||
                    iy >= n[1] + layers || iz < layers ||
                    (s.closed_top && iz >= n[2] + layers);
        if (wall) {
          type = kWall;
        } else {
          for (const IndexRange& c : columns)
            if (ix >= c.lo[0] && ix <= c.hi[0] && iy >= c.lo[1] && iy <= c.hi[1] &&
                iz >= c.lo[2] && iz <= c.hi[2])
              type = kFluid;
        }
        if (type == kGhost) continue;
        p.type.push_back(type);
        p.pos.push_back(s.origin[0] + l0 * (ix - layers));
        p.pos.push_back(s.origin[1] + l0 * (iy - layers));
        p.pos.push_back(s.origin[2] + l0 * (iz - layers));
      }
  const std::size_t count = p.type.size();
  p.vel.assign(3 * count, 0.0);
  p.acc.assign(3 * count, 0.0);
  p.prs.assign(count, 0.0);

  const std::string file = s.source.empty() ? s.name : s.source.string();
  auto check = [&](const std::optional<long>& want, int type, const char* key) {
    long got = static_cast<long>(p.count(type));
    if (want && *want != got)
      throw SceneError(file, std::string("expect.") + key,
                       "generation made " + std::to_string(got) + " particles, the scene expects " +
                           std::to_string(*want));
  };
  check(s.expect_fluid, kFluid, "fluid");
  check(s.expect_wall, kWall, "wall");
  return p;
}

std::uint64_t checksum(const ParticleSet& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  mix(s.type.data(), s.type.size() * sizeof(int));
  mix(s.pos.data(), s.pos.size() * sizeof(double));
  mix(s.vel.data(), s.vel.size() * sizeof(double));
  mix(s.prs.data(), s.prs.size() * sizeof(double));
  return h;
}

}  // namespace mps
