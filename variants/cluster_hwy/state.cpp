// cluster_hwy state: the list's buffer, loading, and the list statistics (baseline code).
#include "variants/cluster_hwy/state.hpp"

namespace mps {

ClusterHwyState::ClusterHwyState(const Params& p, const SolverOptions& o) : NlistHwyState(p, o) {
  // The buffer is the whole bucket margin: every pair within re + buffer at a build is in the
  // 27 buckets around a particle, and the list stays complete while every particle has moved
  // less than half of it since.
  skin = p.bucket_edge - p.re;
  list_radius2 = (p.re + skin) * (p.re + skin);
  j_lanes = lane_mask == 0xFF ? 0xF : 0x7;
}

void ClusterHwyState::load(const ParticleSet& s) {
  NlistState::load(s);
  cluster_first.clear(), cluster_count.clear(), row_walls.clear(), row_fluid.clear();
  box.clear(), row_lists.clear(), colour_rows.clear(), colour_start.clear();
  listed_cluster_pairs = listed_lanes = listed_in_range = 0;
  list_builds = steps_checked = 0;
}

std::vector<std::pair<std::string, double>> ClusterHwyState::counters() const {
  const double builds = static_cast<double>(list_builds);
  const double per_build = builds > 0 ? 1.0 / builds : 0.0;
  return {
      {"cluster_list_builds", builds},
      // Checks that kept the list, two a step (after update1 and update2), plus the builds.
      {"cluster_list_checks_per_build",
       builds > 0 ? (static_cast<double>(steps_checked) + builds) / builds : 0.0},
      {"cluster_pairs_per_build", listed_cluster_pairs * per_build},
      {"cluster_pairs_per_fluid_particle",
       live > walls() ? listed_cluster_pairs * per_build / (live - walls()) : 0.0},
      // Pair lanes a walk evaluates for each pair within re (at the builds' positions): the
      // cluster scheme's overhead.
      {"pair_lanes_per_in_range_pair", listed_in_range > 0 ? listed_lanes / listed_in_range : 0.0},
      {"in_range_pairs_per_fluid_particle",
       live > walls() ? listed_in_range * per_build / (live - walls()) : 0.0},
      {"wall_wall_pairs_summed_once", static_cast<double>(static_wall_pairs)},
  };
}

}  // namespace mps
