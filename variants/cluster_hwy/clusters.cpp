// cluster_hwy clusters: rows cut into clusters of 4, their boxes, the rows' colours (baseline).
#include "variants/cluster_hwy/clusters.hpp"

#include <algorithm>

#include "kernels/dry_walls.hpp"

namespace mps::cluster_hwy {

namespace {

constexpr int kM = ClusterHwyState::kClusterSize;

// The sorted range of row r of a kind (its keys follow the walls' B when fluid).
int row_start(const ClusterHwyState& s, bool fluid, int r, int bx) {
  return s.bucket_start[(fluid ? s.params.buckets : 0) + r * s.params.nbx + bx];
}

}  // namespace

void form_clusters(ClusterHwyState& s, const std::vector<unsigned char>& wet) {
  const Params& p = s.params;
  const int rows = p.nby * p.nbz;
  s.row_walls.assign(rows + 1, 0), s.row_fluid.assign(rows + 1, 0);
  const auto clusters_of = [&](bool fluid, int r) {
    return (row_start(s, fluid, r, p.nbx) - row_start(s, fluid, r, 0) + kM - 1) / kM;
  };
  for (int r = 0; r < rows; ++r) s.row_walls[r + 1] = s.row_walls[r] + clusters_of(false, r);
  s.row_fluid[0] = s.row_walls[rows];
  for (int r = 0; r < rows; ++r) s.row_fluid[r + 1] = s.row_fluid[r] + clusters_of(true, r);
  const int clusters = s.row_fluid[rows];
  s.cluster_first.resize(clusters), s.cluster_count.resize(clusters), s.box.resize(clusters);
#pragma omp parallel for schedule(static)
  for (int r = 0; r < rows; ++r)
    for (int kind = 0; kind < 2; ++kind) {
      const bool fluid = kind == 1;
      const int begin = row_start(s, fluid, r, 0), end = row_start(s, fluid, r, p.nbx);
      int c = fluid ? s.row_fluid[r] : s.row_walls[r];
      for (int k = begin; k < end; k += kM, ++c) {
        const int count = std::min(kM, end - k);
        s.cluster_first[c] = k, s.cluster_count[c] = static_cast<unsigned char>(count);
        std::array<double, 6>& b = s.box[c];
        b = {s.x[k], s.y[k], s.z[k], s.x[k], s.y[k], s.z[k]};
        for (int q = k + 1; q < k + count; ++q) {
          const double at[3] = {s.x[q], s.y[q], s.z[q]};
          for (int a = 0; a < 3; ++a)
            b[a] = std::min(b[a], at[a]), b[3 + a] = std::max(b[3 + a], at[a]);
        }
      }
    }
  // Walls the scene lets skip: pressure 0 (their densities are summed all the same).
  for (int k = 0; k < s.walls(); ++k) s.dry[k] = dry_wall(p, wet, kWall, s.x[k], s.y[k], s.z[k]);
  // The rows holding fluid, by colour (y mod 3, z mod 3), each colour in row order.
  s.colour_start.assign(ClusterHwyState::kColours + 1, 0);
  const auto colour = [&](int r) { return (r % p.nby) % 3 + 3 * ((r / p.nby) % 3); };
  for (int r = 0; r < rows; ++r)
    if (s.row_fluid[r + 1] > s.row_fluid[r]) ++s.colour_start[colour(r) + 1];
  for (int c = 0; c < ClusterHwyState::kColours; ++c) s.colour_start[c + 1] += s.colour_start[c];
  s.colour_rows.resize(s.colour_start.back());
  std::vector<int> at(s.colour_start.begin(), s.colour_start.end() - 1);
  for (int r = 0; r < rows; ++r)
    if (s.row_fluid[r + 1] > s.row_fluid[r]) s.colour_rows[at[colour(r)]++] = r;
  s.row_lists.resize(rows);
}

ClusterRange clusters_over(const ClusterHwyState& s, bool fluid, int r, int bx_lo, int bx_hi) {
  const int start = row_start(s, fluid, r, 0);
  const int a = row_start(s, fluid, r, bx_lo), e = row_start(s, fluid, r, bx_hi + 1);
  const int base = fluid ? s.row_fluid[r] : s.row_walls[r];
  if (a >= e) return {base, base};
  return {base + (a - start) / kM, base + (e - 1 - start) / kM + 1};
}

BucketSpan bucket_span(const ClusterHwyState& s, int c) {
  const Params& p = s.params;
  const int first = s.cluster_first[c], last = first + s.cluster_count[c] - 1;
  return {(s.sorted_key[first] - p.buckets) % p.nbx, (s.sorted_key[last] - p.buckets) % p.nbx};
}

}  // namespace mps::cluster_hwy
