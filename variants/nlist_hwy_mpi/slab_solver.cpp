// The hybrid MPI + OpenMP solver (slab_solver.hpp): one exchange a step of a halo three
// effective radii deep, so the inner variant's kernels run unchanged on each rank.
#include "variants/nlist_hwy_mpi/slab_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "kernels/phase.hpp"
#include "variants/common/mpi_world.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class T>
void append(std::vector<char>& bytes, const T& item) {
  const char* p = reinterpret_cast<const char*>(&item);
  bytes.insert(bytes.end(), p, p + sizeof(T));
}

template <class T>
void unpack(const std::vector<char>& bytes, std::vector<T>& out) {
  const std::size_t n = bytes.size() / sizeof(T);
  const std::size_t at = out.size();
  out.resize(at + n);
  if (n) std::memcpy(static_cast<void*>(out.data() + at), bytes.data(), n * sizeof(T));
}

bool by_id(const auto& a, const auto& b) {
  return a.id < b.id;
}

double model_cost(int type) {
  return type == kFluid ? 1.0 : type == kWall ? SlabSolver::kWallCost : 0.0;
}

// Test hook: MPS_INJECT_FAULT=rank_exit ends the last rank at step 3 without a word to the
// others, as a crashed node would.
bool rank_exit_injected() {
  const char* f = std::getenv("MPS_INJECT_FAULT");
  return f && std::string_view(f) == "rank_exit";
}

}  // namespace

Balance balance_from_environment() {
  const char* b = std::getenv("MPS_MPI_BALANCE");
  if (!b || !*b || std::string_view(b) == "time") return Balance::time;
  if (std::string_view(b) == "count") return Balance::count;
  if (std::string_view(b) == "static") return Balance::fixed;
  throw std::invalid_argument("MPS_MPI_BALANCE=" + std::string(b) +
                              ": time (measured work, the default), count or static");
}

SlabSolver::SlabSolver(const Params& p, const SolverOptions& o, const VariantEntry& inner)
    : params_(p), inner_(inner.make(p, o)), balance_(balance_from_environment()) {
  mpi::init();
  rank_ = mpi::rank(), ranks_ = mpi::size();
  cuts_ = slabs::Cuts(ranks_);
}

SlabSolver::SlabSolver(const SlabSolver& o)
    : params_(o.params_),
      inner_(o.inner_->clone()),
      balance_(o.balance_),
      rank_(o.rank_),
      ranks_(o.ranks_),
      particles_(o.particles_),
      cuts_(o.cuts_),
      owned_(o.owned_),
      halo_(o.halo_),
      inner_ahead_(o.inner_ahead_),
      exchanged_(o.exchanged_),
      global_(o.global_),
      steps_(o.steps_),
      stats_(o.stats_),
      compute_since_balance_(o.compute_since_balance_) {}

std::unique_ptr<Solver> SlabSolver::clone() const {
  return std::make_unique<SlabSolver>(*this);
}

void SlabSolver::assign(const Solver& other) {
  const auto& o = dynamic_cast<const SlabSolver&>(other);
  inner_->assign(*o.inner_);
  particles_ = o.particles_, cuts_ = o.cuts_, owned_ = o.owned_, halo_ = o.halo_;
  inner_ahead_ = o.inner_ahead_, exchanged_ = o.exchanged_, global_ = o.global_;
  steps_ = o.steps_, stats_ = o.stats_, compute_since_balance_ = o.compute_since_balance_;
}

double SlabSolver::halo_width() const {
  // update1 moves a fluid particle by (u + a dt) dt, a = viscosity + gravity; the viscous part
  // is below A1 n 2 |u|max for a number density n, taken up to 3 n0 (compressed fluid).
  double vmax = 0;
  for (const SlabParticle& q : owned_)
    if (q.type == kFluid)
      vmax = std::max(vmax, std::sqrt(q.u[0] * q.u[0] + q.u[1] * q.u[1] + q.u[2] * q.u[2]));
  vmax = mpi::max_over_ranks(vmax);
  const double g = std::hypot(params_.gravity[0], params_.gravity[1], params_.gravity[2]);
  const double dt = params_.dt;
  const double move = 1.01 * (vmax * (1 + 6 * params_.A1 * params_.n0 * dt) + g * dt) * dt;
  if (!std::isfinite(move)) return kHaloRadii * params_.re;  // the guard stops the run
  return kHaloRadii * params_.re + 2 * move;
}

slabs::Profile SlabSolver::rank_profile(double scale) const {
  slabs::Profile p;
  p.x0 = params_.domain_min[0];
  p.width = params_.bucket_edge;
  p.cost.assign(
      static_cast<std::size_t>((params_.domain_max[0] - params_.domain_min[0]) / p.width) + 1, 0);
  for (const SlabParticle& q : owned_)
    if (q.type != kGhost) p.cost[p.bin(q.x[0])] += scale * model_cost(q.type);
  return p;
}

slabs::Profile SlabSolver::cost_profile(double seconds) const {
  double mine = 0;
  for (const SlabParticle& q : owned_) mine += model_cost(q.type);
  // Measured: this rank's seconds spread over its particles by the model's weights.
  slabs::Profile p = rank_profile(seconds > 0 && mine > 0 ? seconds / mine : 1.0);
  mpi::sum_over_ranks(p.cost);
  return p;
}

void SlabSolver::load(const ParticleSet& s) {
  particles_ = s.size();
  steps_ = 0, stats_ = {}, compute_since_balance_ = 0;
  if (ranks_ == 1) {  // one rank is the inner variant itself: the same calls on the same state
    inner_->load(s);
    owned_.clear(), halo_.clear();
    inner_ahead_ = true, exchanged_ = true;
    return;
  }
  owned_.clear();
  std::vector<SlabParticle> all(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    SlabParticle& q = all[i];
    q = SlabParticle{static_cast<std::int64_t>(i), s.type[i], 0, {}, {}, {}, s.prs[i]};
    for (int d = 0; d < 3; ++d)
      q.x[d] = s.pos[3 * i + d], q.u[d] = s.vel[3 * i + d], q.a[d] = s.acc[3 * i + d];
  }
  // The first cuts balance the model's cost; every rank holds the same state, so the same cuts.
  std::swap(owned_, all);
  cuts_ = slabs::balanced_cuts(rank_profile(1.0), ranks_, slabs::Cuts(ranks_));
  std::erase_if(owned_, [&](const SlabParticle& q) { return cuts_.owner(q.x[0]) != rank_; });
  inner_ahead_ = false;
  exchange_halo();
  load_local();
  stats_ = {};  // the counters describe the steps' exchanges only
}

void SlabSolver::sync() const {
  if (!inner_ahead_ || ranks_ == 1) return;
  const ParticleSet& c = inner_->canonical();
  for (std::size_t i = 0; i < owned_.size(); ++i) {
    SlabParticle& q = owned_[i];
    q.type = c.type[i], q.p = c.prs[i];
    for (int d = 0; d < 3; ++d)
      q.x[d] = c.pos[3 * i + d], q.u[d] = c.vel[3 * i + d], q.a[d] = c.acc[3 * i + d];
  }
  inner_ahead_ = false;
}

void SlabSolver::rebalance() {
  if (balance_ == Balance::fixed || steps_ == 0 || steps_ % kRebalanceEvery) return;
  const double seconds = balance_ == Balance::time ? compute_since_balance_ : 0.0;
  compute_since_balance_ = 0;
  const slabs::Profile p = cost_profile(seconds);
  double uneven;
  if (balance_ == Balance::time) {  // the measured times themselves say how uneven
    const std::vector<double> t = mpi::all_gather(seconds);
    double sum = 0, most = 0;
    for (double v : t) sum += v, most = std::max(most, v);
    uneven = sum > 0 ? most / (sum / ranks_) : 1.0;
  } else {
    uneven = slabs::imbalance(p, cuts_);
  }
  if (uneven <= kRebalanceAbove) return;
  cuts_ = slabs::balanced_cuts(p, ranks_, cuts_);
  stats_.rebalances += 1;
}

void SlabSolver::migrate() {
  std::vector<std::vector<char>> send(ranks_), recv;
  std::size_t kept = 0, moved = 0;
  for (const SlabParticle& q : owned_) {
    const int to = q.type == kGhost ? rank_ : cuts_.owner(q.x[0]);  // a ghost stays where it left
    if (to == rank_) {
      owned_[kept++] = q;
    } else {
      append(send[to], q);
      ++moved;
    }
  }
  owned_.resize(kept);
  double bytes = 0;
  for (const auto& b : send) bytes += static_cast<double>(b.size());
  const mpi::ExchangeTimes t = mpi::all_to_all(send, recv);
  for (const auto& b : recv) unpack(b, owned_);
  std::sort(owned_.begin(), owned_.end(), by_id<SlabParticle, SlabParticle>);
  stats_.migrated += static_cast<double>(moved);
  stats_.bytes += bytes;
  stats_.wait += t.wait_seconds, stats_.transfer += t.transfer_seconds;
}

void SlabSolver::exchange_halo() {
  const double h = halo_width();
  std::vector<std::vector<char>> send(ranks_), recv;
  for (const SlabParticle& q : owned_) {
    if (q.type == kGhost) continue;
    const HaloParticle copy{q.id, q.type, 0, {q.x[0], q.x[1], q.x[2]}, {q.u[0], q.u[1], q.u[2]}};
    const int last = cuts_.last_holder(q.x[0], h);
    for (int r = cuts_.first_holder(q.x[0], h); r <= last; ++r)
      if (r != rank_) append(send[r], copy);
  }
  double bytes = 0;
  for (const auto& b : send) bytes += static_cast<double>(b.size());
  const mpi::ExchangeTimes t = mpi::all_to_all(send, recv);
  halo_.clear();
  for (const auto& b : recv) unpack(b, halo_);
  std::sort(halo_.begin(), halo_.end(), by_id<HaloParticle, HaloParticle>);
  stats_.bytes += bytes;
  stats_.wait += t.wait_seconds, stats_.transfer += t.transfer_seconds;
}

void SlabSolver::load_local() {
  ParticleSet local;
  local.resize(owned_.size() + halo_.size());
  for (std::size_t i = 0; i < owned_.size(); ++i) {
    const SlabParticle& q = owned_[i];
    local.type[i] = q.type, local.prs[i] = q.p;
    for (int d = 0; d < 3; ++d)
      local.pos[3 * i + d] = q.x[d], local.vel[3 * i + d] = q.u[d], local.acc[3 * i + d] = q.a[d];
  }
  for (std::size_t j = 0; j < halo_.size(); ++j) {
    const HaloParticle& q = halo_[j];
    const std::size_t i = owned_.size() + j;
    local.type[i] = q.type, local.prs[i] = 0;
    for (int d = 0; d < 3; ++d)
      local.pos[3 * i + d] = q.x[d], local.vel[3 * i + d] = q.u[d], local.acc[3 * i + d] = 0;
  }
  inner_->load(local);
  exchanged_ = true;
}

void SlabSolver::refresh() {
  const Phase phase(Kernel::exchange);
  const auto t0 = std::chrono::steady_clock::now();
  const double waits = stats_.wait + stats_.transfer;
  sync();
  if (rank_exit_injected() && rank_ == ranks_ - 1 && steps_ == 3) {
    std::fprintf(stderr, "rank %d: MPS_INJECT_FAULT=rank_exit: exiting at step 3\n", rank_);
    std::_Exit(3);
  }
  rebalance();
  migrate();
  exchange_halo();
  load_local();
  double owned_live = 0;
  for (const SlabParticle& q : owned_) owned_live += q.type != kGhost;
  stats_.exchanges += 1;
  stats_.owned += owned_live;
  stats_.halo += static_cast<double>(halo_.size());
  // Packing, unpacking, sorting and the inner solver's load: the exchange less its MPI calls.
  const double setup = seconds_since(t0) - (stats_.wait + stats_.transfer - waits);
  stats_.setup += setup;
  compute_since_balance_ += setup;
}

void SlabSolver::run(Kernel k) {
  if (ranks_ > 1 && !exchanged_ && (k == Kernel::bucket || k == Kernel::pressure_output)) {
    refresh();
    // A pressure for output after update2: the freshly loaded set needs its buckets first.
    if (k == Kernel::pressure_output) inner_->run(Kernel::bucket), inner_->run(Kernel::relocate);
  }
  global_ = {};
  const auto t0 = std::chrono::steady_clock::now();
  inner_->run(k);
  const double t = seconds_since(t0);
  stats_.compute += t, compute_since_balance_ += t;
  inner_ahead_ = true;
  if (k == Kernel::update1 || k == Kernel::update2) exchanged_ = false;
  if (k == Kernel::update2) ++steps_;
}

const ParticleSet& SlabSolver::canonical() {
  if (ranks_ == 1) return inner_->canonical();
  if (global_.size() == particles_ && particles_ > 0) return global_;
  sync();
  std::vector<char> mine;
  mine.reserve(owned_.size() * sizeof(SlabParticle));
  for (const SlabParticle& q : owned_) append(mine, q);
  std::vector<SlabParticle> all;
  unpack(mpi::all_gather(mine), all);
  if (all.size() != particles_)
    throw std::logic_error("the ranks own " + std::to_string(all.size()) + " particles of " +
                           std::to_string(particles_));
  global_.resize(particles_);
  for (const SlabParticle& q : all) {
    const auto i = static_cast<std::size_t>(q.id);
    global_.type[i] = q.type, global_.prs[i] = q.p;
    for (int d = 0; d < 3; ++d)
      global_.pos[3 * i + d] = q.x[d], global_.vel[3 * i + d] = q.u[d],
                          global_.acc[3 * i + d] = q.a[d];
  }
  return global_;
}

std::optional<Instability> SlabSolver::check_stability() const {
  if (ranks_ == 1) return inner_->check_stability();
  sync();
  std::optional<Instability> mine =
      find_instability(owned_.size(), params_.sound_speed, [this](std::size_t i) {
        const SlabParticle& q = owned_[i];
        return ParticleView{q.type, q.x[0], q.x[1], q.x[2], q.u[0], q.u[1], q.u[2]};
      });
  // The lowest rank that found one names it (by particle id) to every rank.
  const int first = mpi::min_over_ranks(mine ? rank_ : ranks_);
  if (first == ranks_) return std::nullopt;
  std::string reason = mine ? mine->reason : "";
  long particle = mine ? static_cast<long>(owned_[static_cast<std::size_t>(mine->particle)].id) : 0;
  reason = mpi::broadcast(reason, first);
  particle = std::stol(mpi::broadcast(std::to_string(particle), first));
  return Instability{particle, reason};
}

std::size_t SlabSolver::ghost_count() const {
  if (ranks_ == 1) return inner_->ghost_count();
  sync();
  long long ghosts = 0;
  for (const SlabParticle& q : owned_) ghosts += q.type == kGhost;
  return static_cast<std::size_t>(mpi::sum_over_ranks(ghosts));
}

std::vector<std::pair<std::string, double>> SlabSolver::counters() const {
  // The inner variant's counters are rank 0's; then the decomposition's, per rank.
  std::vector<std::pair<std::string, double>> out = inner_->counters();
  out.emplace_back("ranks", ranks_);
  const double n = stats_.exchanges > 0 ? stats_.exchanges : 1;
  const std::vector<std::pair<std::string, double>> mine = {
      {"particles",
       ranks_ == 1 ? static_cast<double>(particles_ - inner_->ghost_count()) : stats_.owned / n},
      {"halo_particles", stats_.halo / n},
      {"bytes_sent_per_step", stats_.bytes / n},
      {"migrated_per_step", stats_.migrated / n},
      {"wait_seconds", stats_.wait},
      {"transfer_seconds", stats_.transfer},
      {"setup_seconds", stats_.setup},
      {"compute_seconds", stats_.compute},
  };
  for (const auto& [name, value] : mine) {
    const std::vector<double> all = mpi::all_gather(value);
    for (int r = 0; r < ranks_; ++r)
      out.emplace_back("rank" + std::to_string(r) + "_" + name, all[static_cast<std::size_t>(r)]);
  }
  out.emplace_back("exchanges", stats_.exchanges);
  out.emplace_back("rebalances", stats_.rebalances);
  return out;
}

}  // namespace mps
