// The SoA layouts' cell list (the soa_avx512 family): a counting sort of particle ids by
// bucket, ids ascending within a bucket, so the 3 buckets of a row are one contiguous range.
// A State provides params, size(), type, x, y, z, bucket_start (buckets + 1), bucket_fill
// (buckets) and bucket_particles. Internal linkage: included by AVX-512 translation units.
#pragma once

#include <algorithm>

#include "kernels/params.hpp"
#include "kernels/particles.hpp"

namespace mps {
namespace {

template <class State>
void build_cell_list(State& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  int* start = s.bucket_start.data();
  int* fill = s.bucket_fill.data();
  std::fill(s.bucket_start.begin(), s.bucket_start.end(), 0);
  for (int i = 0; i < n; ++i)
    if (s.type[i] != kGhost) ++start[bucket_of(p, s.x[i], s.y[i], s.z[i]) + 1];
  for (int b = 0; b < p.buckets; ++b) start[b + 1] += start[b];
  for (int b = 0; b < p.buckets; ++b)
    fill[b] = start[b];  // (std::copy here trips gcc 12's -Wstringop-overflow)
  for (int i = 0; i < n; ++i)
    if (s.type[i] != kGhost) s.bucket_particles[fill[bucket_of(p, s.x[i], s.y[i], s.z[i])]++] = i;
}

}  // namespace
}  // namespace mps
