// Particle generation on the integer lattice, and state utilities.
#include "kernels/particles.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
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
// Upper bounds, with room, over the variants (tests/python/test_faults.py holds each variant's
// measured peak against them): a list variant takes about 1 kB a particle (dambreak_41352:
// 68 MB against 29 MB for aos_serial); an AoSoA bucket holds up to 27 lattice points, so 32
// slots of 60 bytes, doubled when a bucket overflows.
constexpr double kBytesPerParticle = 4096, kBytesPerBucket = 4096, kBaseBytes = 64e6;
long long g_max_particles = -1;  // -1: MPS_MAX_PARTICLES or the default

double available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  long long kib = 0;
  while (in >> key >> kib) {
    if (key == "MemAvailable:") return 1024.0 * kib;
    in.ignore(256, '\n');
  }
  return -1;
}

std::string with_units(double bytes) {
  char b[32];
  std::snprintf(b, sizeof b, bytes >= 1e9 ? "%.1f GB" : "%.0f MB",
                bytes >= 1e9 ? bytes / 1e9 : bytes / 1e6);
  return b;
}
}  // namespace

void set_max_particles(long long n) {
  g_max_particles = n;
}

long long max_particles() {
  if (g_max_particles > 0) return g_max_particles;
  const char* v = std::getenv("MPS_MAX_PARTICLES");
  return v && std::atoll(v) > 0 ? std::atoll(v) : 10'000'000LL;
}

SceneSize estimate_size(const Scene& s) {
  SceneSize size;
  const long long layers = s.wall_layers;
  std::array<long long, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = std::llround(s.tank[a] / s.spacing);
  const long long nx = n[0] + 2 * layers, ny = n[1] + 2 * layers, nz = n[2] + 2 * layers;
  // Interior index ranges (inclusive): where a lattice point is not wall.
  const std::array<long long, 3> inner_lo{layers, layers, layers};
  const std::array<long long, 3> inner_hi{n[0] + layers - 1, n[1] + layers - 1,
                                          s.closed_top ? n[2] + layers - 1 : nz - 1};
  size.wall = nx * ny * nz - n[0] * n[1] * (inner_hi[2] - inner_lo[2] + 1);
  // Fluid: the union of the columns clipped to the interior, counted on the grid their
  // boundaries cut (columns may overlap).
  std::vector<std::array<long long, 6>> boxes;
  std::array<std::vector<long long>, 3> cuts;
  for (const Box& b : s.columns) {
    const IndexRange r = lattice_range(b, s.spacing, s.wall_layers);
    std::array<long long, 6> box{};
    bool empty = false;
    for (int a = 0; a < 3; ++a) {
      box[a] = std::max<long long>(r.lo[a], inner_lo[a]);
      box[3 + a] = std::min<long long>(r.hi[a], inner_hi[a]);
      empty = empty || box[a] > box[3 + a];
    }
    if (empty) continue;
    boxes.push_back(box);
    for (int a = 0; a < 3; ++a) cuts[a].push_back(box[a]), cuts[a].push_back(box[3 + a] + 1);
  }
  for (auto& c : cuts)
    std::sort(c.begin(), c.end()), c.erase(std::unique(c.begin(), c.end()), c.end());
  for (std::size_t i = 0; i + 1 < cuts[0].size(); ++i)
    for (std::size_t j = 0; j + 1 < cuts[1].size(); ++j)
      for (std::size_t k = 0; k + 1 < cuts[2].size(); ++k) {
        const long long x = cuts[0][i], y = cuts[1][j], z = cuts[2][k];
        for (const auto& b : boxes)
          if (x >= b[0] && x <= b[3] && y >= b[1] && y <= b[4] && z >= b[2] && z <= b[5]) {
            size.fluid += (cuts[0][i + 1] - x) * (cuts[1][j + 1] - y) * (cuts[2][k + 1] - z);
            break;
          }
      }
  // The bucket grid of make_params, in doubles (it may not fit an int: that is refused).
  const double margin = s.wall_layers * s.spacing;
  const double edge = s.physics.radius_ratio * s.spacing * (1.0 + s.physics.bucket_margin);
  double z_extent = s.tank[2] + s.headroom_layers * s.spacing;
  if (s.closed_top) z_extent = std::max(z_extent, s.tank[2] + margin);
  const double extents[3] = {s.tank[0] + 2 * margin, s.tank[1] + 2 * margin, z_extent + margin};
  double buckets = 1;
  for (double e : extents) buckets *= std::floor(e / edge) + 3;
  size.buckets = buckets < 9e18 ? static_cast<long long>(buckets) : LLONG_MAX;
  size.bytes = kBaseBytes + kBytesPerParticle * static_cast<double>(size.particles()) +
               kBytesPerBucket * buckets;
  return size;
}

void check_scene_size(const Scene& s) {
  const SceneSize size = estimate_size(s);
  const std::string file = s.source.empty() ? s.name : s.source.string();
  const std::string made = std::to_string(size.fluid) + " fluid and " + std::to_string(size.wall) +
                           " wall particles, " + std::to_string(size.buckets) + " buckets";
  auto refuse = [&](const std::string& why) {
    throw SceneError(file, "tank / spacing", "the scene would make " + made + ": " + why);
  };
  auto check = [&](const std::optional<long>& want, long long got, const char* key) {
    if (want && *want != got)
      throw SceneError(file, std::string("expect.") + key,
                       "the geometry makes " + std::to_string(got) + " " + key +
                           " particles, the scene expects " + std::to_string(*want));
  };
  check(s.expect_fluid, size.fluid, "fluid");
  check(s.expect_wall, size.wall, "wall");
  if (size.particles() > 2147483647LL) refuse("more than 2^31 - 1 particles cannot be indexed");
  if (size.buckets > 2147483647LL)
    refuse("more than 2^31 - 1 buckets cannot be indexed (a smaller headroom_layers helps)");
  if (size.particles() > max_particles())
    refuse("more than the limit of " + std::to_string(max_particles()) +
           " particles (raise it with mps --max-particles N or MPS_MAX_PARTICLES)");
  if (const double avail = available_memory_bytes(); avail > 0 && size.bytes > avail)
    refuse("about " + with_units(size.bytes) + " of memory, and this machine has " +
           with_units(avail) + " available");
}

ParticleSet generate_particles(const Scene& s) {
  check_scene_size(s);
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
        bool wall = ix < layers || ix >= n[0] + layers || iy < layers || iy >= n[1] + layers ||
                    iz < layers || (s.closed_top && iz >= n[2] + layers);
        if (wall) {
          type = kWall;
        } else {
          for (const IndexRange& c : columns)
            if (ix >= c.lo[0] && ix <= c.hi[0] && iy >= c.lo[1] && iy <= c.hi[1] && iz >= c.lo[2] &&
                iz <= c.hi[2])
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

  // The estimate that let this run is exact: a difference is a bug in one of the two.
  const SceneSize size = estimate_size(s);
  if (size.fluid != static_cast<long long>(p.count(kFluid)) ||
      size.wall != static_cast<long long>(p.count(kWall)))
    throw std::logic_error("estimate_size counted " + std::to_string(size.fluid) + " fluid and " +
                           std::to_string(size.wall) + " wall particles, generation made " +
                           std::to_string(p.count(kFluid)) + " and " +
                           std::to_string(p.count(kWall)));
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
