// The canonical particle state (AoS, in particle-id order) and its generation from a scene.
#pragma once

#include <cstdint>
#include <vector>

#include "kernels/pair_interactions.hpp"
#include "kernels/params.hpp"
#include "kernels/scene.hpp"

namespace mps {

// Textbook layout: Pos[3i+k], Vel[3i+k], Acc[3i+k], Prs[i], Typ[i].
struct ParticleSet {
  std::vector<double> pos, vel, acc, prs;
  std::vector<int> type;

  std::size_t size() const { return type.size(); }
  void resize(std::size_t n);
  std::size_t count(int t) const;
};

// What a scene makes, counted from its geometry in 64-bit arithmetic before anything is built:
// the generator's exact particle counts, the bucket grid, and a bound on a solver's memory.
struct SceneSize {
  long long fluid = 0, wall = 0, buckets = 0;
  double bytes = 0;  // upper bound over the variants (bytes per particle and per bucket, measured)
  long long particles() const { return fluid + wall; }
};
SceneSize estimate_size(const Scene& scene);

// The largest scene built: at most this many particles (default 10 million; MPS_MAX_PARTICLES
// or mps --max-particles), and no more memory than the machine has available.
void set_max_particles(long long n);
long long max_particles();

// Throws SceneError (exit 2) naming the estimate when the scene exceeds a bound or its expect
// block disagrees with the counts. Called before every generation and parameter set-up.
void check_scene_size(const Scene& scene);

// Lattice generation on integer indices (docs/physics.md, "Particle generation and scenes").
// Throws SceneError when the scene is too large or its expect block disagrees.
ParticleSet generate_particles(const Scene& scene);

// True when the point lies outside the domain box (the particle must become a ghost).
// Written as "not inside" so a NaN coordinate counts as outside: it then never reaches a
// bucket index, and the stability guard reports the ghost's non-finite position.
inline bool outside_domain(const Params& p, double x, double y, double z) {
  return !(x <= p.domain_max[0] && x >= p.domain_min[0] && y <= p.domain_max[1] &&
           y >= p.domain_min[1] && z <= p.domain_max[2] && z >= p.domain_min[2]);
}

// Bucket coordinate on one axis: floor((x - min) / DB) + 1 (x - min >= 0 in the domain).
inline int bucket_coord(double x, double min, double inv_edge) {
  return static_cast<int>((x - min) * inv_edge) + 1;
}

// The bucket coordinates of a point; its bucket is z nbxy + y nbx + x.
struct BucketCoords {
  int x, y, z;
};

inline BucketCoords bucket_coords(const Params& p, double x, double y, double z) {
  return {bucket_coord(x, p.domain_min[0], p.bucket_edge_inv),
          bucket_coord(y, p.domain_min[1], p.bucket_edge_inv),
          bucket_coord(z, p.domain_min[2], p.bucket_edge_inv)};
}

inline int bucket_of(const Params& p, double x, double y, double z) {
  const BucketCoords c = bucket_coords(p, x, y, z);
  return c.z * p.nbxy + c.y * p.nbx + c.x;
}

// Order-independent summary of a state in id order: FNV-1a over the raw bits of type,
// position, velocity and pressure. Equal states give equal checksums.
std::uint64_t checksum(const ParticleSet& s);

}  // namespace mps
