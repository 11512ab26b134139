// nlist_avx512 state conversions (baseline code: runs before availability is known).
#include "variants/nlist_avx512/state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mps {

NlistState::NlistState(const Params& prm, const SolverOptions& o)
    : params(prm),
      skin(kSkin * prm.re),
      affinity(o.tuning.schedule == Schedule::affinity),
      lane_mask(simd_lane_mask()) {
  list_radius2 = (prm.re + skin) * (prm.re + skin);
}

void NlistState::load(const ParticleSet& s) {
  const std::size_t n = s.size();
  for (auto* a : {&x, &y, &z, &u, &v, &w, &ax, &ay, &az, &p}) a->assign(n, 0.0);
  type = s.type;
  id.resize(n);
  where.resize(n);
  left_at.assign(n, {0.0, 0.0, 0.0});
  for (std::size_t i = 0; i < n; ++i) {
    id[i] = where[i] = static_cast<int>(i);
    x[i] = s.pos[3 * i], y[i] = s.pos[3 * i + 1], z[i] = s.pos[3 * i + 2];
    u[i] = s.vel[3 * i], v[i] = s.vel[3 * i + 1], w[i] = s.vel[3 * i + 2];
    ax[i] = s.acc[3 * i], ay[i] = s.acc[3 * i + 1], az[i] = s.acc[3 * i + 2];
    p[i] = s.prs[i];
    if (type[i] == kGhost) {
      left_at[i] = {x[i], y[i], z[i]};  // id i = sorted index i until the first sort
      x[i] = y[i] = z[i] = kFarAway;
    }
  }
  std::vector<double> walls_now;
  for (std::size_t i = 0; i < n; ++i)
    if (s.type[i] == kWall) walls_now.insert(walls_now.end(), {x[i], y[i], z[i]});
  walls_unchanged = !wall_density_sorted.empty() && walls_now == loaded_walls &&
                    wall_density_sorted.size() * 3 == walls_now.size();
  loaded_walls = std::move(walls_now);
  // Until the first bucket build (which sorts), the ghosts are not yet at the end.
  live = static_cast<int>(n);
  bucket_start.assign(2 * params.buckets + 1, 0);
  wall_density.assign(n, 0.0);
  wall_sum.clear();  // laid out by the number of walls
  fluid_density_ready = false;
  phase.reset();
  ell.clear(), ell_offset.clear(), ell_length.clear();
  ell_used = 0;
  share.clear();
  x0.assign(n, 0.0), y0.assign(n, 0.0), z0.assign(n, 0.0);
}

ParticleView NlistState::view(std::size_t i) const {
  const std::size_t k = static_cast<std::size_t>(where[i]);
  if (type[k] == kGhost)
    return {kGhost, left_at[i][0], left_at[i][1], left_at[i][2], u[k], v[k], w[k]};
  return {type[k], x[k], y[k], z[k], u[k], v[k], w[k]};
}

bool NlistState::certainly_stable() const {
  const double c2 = params.sound_speed * params.sound_speed;
  const int n = static_cast<int>(size());
  bool doubtful = false;
  // A sum of non-finite parts is not finite; a non-finite speed^2 fails the comparison.
#pragma omp parallel for schedule(static) reduction(|| : doubtful)
  for (int k = walls(); k < n; ++k) {
    if (type[k] == kFluid) {
      const double speed2 = u[k] * u[k] + v[k] * v[k] + w[k] * w[k];
      doubtful |= !std::isfinite(x[k] + y[k] + z[k]) || !(speed2 <= c2);
    } else if (type[k] == kGhost) {
      const auto& at = left_at[id[k]];
      doubtful |= !std::isfinite(at[0] + at[1] + at[2]);
    }
  }
  return !doubtful;
}

const ParticleSet& NlistState::canonical() const {
  const std::size_t n = size();
  cache.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = static_cast<std::size_t>(id[k]);
    const ParticleView q = view(i);
    cache.type[i] = type[k];
    cache.pos[3 * i] = q.x, cache.pos[3 * i + 1] = q.y, cache.pos[3 * i + 2] = q.z;
    cache.vel[3 * i] = u[k], cache.vel[3 * i + 1] = v[k], cache.vel[3 * i + 2] = w[k];
    cache.acc[3 * i] = ax[k], cache.acc[3 * i + 1] = ay[k], cache.acc[3 * i + 2] = az[k];
    cache.prs[i] = p[k];
  }
  return cache;
}

float NlistState::float_list_radius2() const {
  const Params& p = params;
  const double extent =
      2.0 * std::max({p.domain_max[0] - p.domain_min[0], p.domain_max[1] - p.domain_min[1],
                      p.domain_max[2] - p.domain_min[2]});
  const float inf = std::numeric_limits<float>::infinity();
  const double ulp = std::nextafter(static_cast<float>(extent), inf) - static_cast<float>(extent);
  const double widened = (std::sqrt(list_radius2) + 2.0 * std::sqrt(3.0) * ulp) * (1.0 + 1e-6);
  return std::nextafter(static_cast<float>(widened * widened), inf);
}

std::vector<std::pair<std::string, double>> NlistState::counters() const {
  double entries = 0, slots = 0;
  for (std::size_t g = 0; g < ell_length.size(); ++g) {
    slots += 8.0 * ell_length[g];
    for (int t = 0; t < 8 * ell_length[g]; ++t)
      entries += ell[ell_offset[g] + t] != static_cast<int>(8 * g + t % 8);
  }
  std::vector<std::pair<std::string, double>> out{
      {"neighbour_list_builds", static_cast<double>(list_builds)},
      {"neighbour_list_rebuilds_mid_step", static_cast<double>(list_rebuilds)},
      {"neighbour_list_partial_rebuilds", static_cast<double>(list_partial_rebuilds)},
      {"neighbour_list_particles_relisted", static_cast<double>(particles_relisted)},
      {"neighbour_list_entries_per_particle", live ? entries / live : 0.0},
      {"padded_list_slots_per_particle", live ? slots / live : 0.0},
      {"wall_wall_pairs_summed_once", static_cast<double>(static_wall_pairs)}};
  if (thread_split_builds > 0)
    for (std::size_t c = 0; c < kThreadSplitCounts.size(); ++c)
      out.emplace_back("affinity_split_" + std::to_string(kThreadSplitCounts[c]) + "_threads",
                       thread_split_sum[c] / thread_split_builds);
  return out;
}

}  // namespace mps
