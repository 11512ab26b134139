// cluster_hwy state: nlist_hwy's sorted arrays (walls, then fluid, in bucket order) cut into
// clusters of 4 consecutive particles along each row of buckets, and the half list of cluster
// pairs (each pair of particles in it once) that lives until a particle may have moved half the
// list's buffer.
#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "variants/nlist_hwy/state.hpp"

namespace mps {

struct ClusterHwyState : NlistHwyState {
  static constexpr int kClusterSize = 4;  // M = N = 4: one cluster is one j vector on AVX2
  // The rows of buckets along x are coloured by (y mod 3, z mod 3): an i-cluster adds to
  // j-clusters of its own row and the 8 around it only, so rows of one colour never add to the
  // same particle, and a colour's rows can run on any threads with the same result.
  static constexpr int kColours = 9;

  // Cluster c: sorted indices [first[c], first[c] + count[c]), count 1 .. 4, never across a row
  // of buckets or a kind; the walls' clusters first, then the fluid's, each in row order.
  std::vector<int> cluster_first;
  std::vector<unsigned char> cluster_count;
  // Row r = z nby + y (buckets r nbx .. r nbx + nbx - 1): its wall clusters
  // [row_walls[r], row_walls[r + 1]) and fluid clusters [row_fluid[r], row_fluid[r + 1]).
  std::vector<int> row_walls, row_fluid;
  // Each cluster's bounding box at the build.
  std::vector<std::array<double, 6>> box;  // x, y, z lows, then highs
  // The half list, a row of buckets r at a time, pruned per i particle: particle m of i-cluster
  // row_fluid[r] + q (entry e = 4 q + m) has the fluid j-clusters j[begin[e] .. walls[e]) (its
  // own cluster first when it has a pair after m there, then clusters after it in sorted order:
  // each pair of particles once) and the wall j-clusters j[walls[e] .. begin[e + 1]); rows past
  // a cluster's count are empty.
  struct RowList {
    std::vector<int> j, begin, walls;
  };
  std::vector<RowList> row_lists;
  // The rows holding fluid, by colour: colour_rows[colour_start[c] .. colour_start[c + 1]).
  std::vector<int> colour_rows, colour_start;
  // The pressure gradient's Pmin of each particle.
  AlignedVector<double> lowest;
  // The j lanes a walk uses (0xF; 0x7 when a fault drops the last lane: fault.hpp).
  unsigned j_lanes = 0xF;
  // List statistics since load: pairs listed at each build, and those within re then.
  double listed_cluster_pairs = 0, listed_lanes = 0, listed_in_range = 0;
  long steps_checked = 0;  // list checks that kept the list (a move within half the buffer)

  ClusterHwyState(const Params& p, const SolverOptions& o);
  void load(const ParticleSet& s);
  std::vector<std::pair<std::string, double>> counters() const;
};

}  // namespace mps
