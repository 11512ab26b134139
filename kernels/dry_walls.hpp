// Dry walls: a wall particle with no fluid particle within re has only wall neighbours, on the
// l0 lattice, so its number density is at most n0 and its pressure exactly 0 (the equation of
// state clips n < n0). A scene may skip computing them ("skip_dry_walls"); a bucket with no
// fluid in it or in its 26 neighbours holds only such walls (buckets are wider than re).
#pragma once

#include <vector>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"

namespace mps {

// wet[b] = 1 when bucket b or one of its 26 neighbours holds a fluid particle (by current
// position); positions of particle i at x[i * stride], y[i * stride], z[i * stride].
void mark_wet_buckets(const Params& p, int n, const int* type, const double* x, const double* y,
                      const double* z, int stride, std::vector<unsigned char>& wet);

namespace {  // internal linkage: also included by AVX-512 translation units

// For the pressure kernels: wet buckets when the scene skips dry walls, else empty.
inline std::vector<unsigned char> wet_buckets_if_skipping(const Params& p, int n, const int* type,
                                                          const double* x, const double* y,
                                                          const double* z, int stride) {
  std::vector<unsigned char> wet;
  if (p.skip_dry_walls) mark_wet_buckets(p, n, type, x, y, z, stride, wet);
  return wet;
}

// A wall particle whose pressure is 0 without computing it (wet empty: skipping is off).
inline bool dry_wall(const Params& p, const std::vector<unsigned char>& wet, int type, double x,
                     double y, double z) {
  return !wet.empty() && type == kWall && !wet[bucket_of(p, x, y, z)];
}

}  // namespace

}  // namespace mps
