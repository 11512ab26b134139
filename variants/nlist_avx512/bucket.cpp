// nlist_avx512 bucket build: a stable counting sort of the whole state by bucket (ghosts last),
// so each bucket, and each row of 3 neighbouring buckets, is one contiguous range.
#include <algorithm>

#include "variants/nlist_avx512/kernels.hpp"

namespace mps::nlist_avx512 {

namespace {

template <class Array>
void permute(Array& a, const std::vector<int>& order, Array& scratch) {
  const int n = static_cast<int>(order.size());
  scratch.resize(a.size());
#pragma omp parallel for schedule(static)
  for (int j = 0; j < n; ++j) scratch[j] = a[order[j]];
  a.swap(scratch);
}

}  // namespace

void bucket(NlistState& s) {
  const Params& p = s.params;
  const int n = static_cast<int>(s.size());
  const int ghosts = p.buckets;  // the key after every bucket
  s.key.resize(n);
  s.order.resize(n);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n; ++k) s.key[k] = s.type[k] == kGhost ? ghosts : bucket_of(p, s.x[k], s.y[k], s.z[k]);
  std::vector<int> start(p.buckets + 2, 0);
  for (int k = 0; k < n; ++k) ++start[s.key[k] + 1];
  for (int b = 0; b <= p.buckets; ++b) start[b + 1] += start[b];
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int k = 0; k < n; ++k) s.order[fill[s.key[k]]++] = k;
  for (auto* a : {&s.x, &s.y, &s.z, &s.u, &s.v, &s.w, &s.ax, &s.ay, &s.az, &s.p}) permute(*a, s.order, s.scratch);
  std::vector<int> ints;
  permute(s.type, s.order, ints);
  permute(s.id, s.order, ints);
  for (int k = 0; k < n; ++k) s.where[s.id[k]] = k;
  std::vector<std::array<double, 3>> places;
  permute(s.left_at, s.order, places);
  s.bucket_start.assign(start.begin(), start.end() - 1);
  s.live = start[p.buckets];
}

}  // namespace mps::nlist_avx512
