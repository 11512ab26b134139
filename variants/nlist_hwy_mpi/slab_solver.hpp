// The hybrid MPI + OpenMP solver: ranks own slabs of the domain along x and run a single-node
// variant's kernels (the "inner" variant, with its OpenMP threads) on their own particles plus
// a halo copied from the neighbouring slabs once a step.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "variants/nlist_hwy_mpi/slabs.hpp"
#include "variants/solver.hpp"

namespace mps {

// A particle a rank owns, as it migrates and as canonical() gathers it.
struct SlabParticle {
  std::int64_t id;
  std::int32_t type, unused;
  double x[3], u[3], a[3], p;
};
// A particle a rank copies into a neighbour's halo: what the step reads of it (the kernels
// recompute acceleration, number density and pressure before any use).
struct HaloParticle {
  std::int64_t id;
  std::int32_t type, unused;
  double x[3], u[3];
};

// How the slab cuts follow the work (MPS_MPI_BALANCE): by each rank's measured compute time
// (time, the default), by particle counts (count: the same cuts on every run, so results
// repeat bit for bit), or never moved from the first, count-balanced cuts (static).
enum class Balance { time, count, fixed };
Balance balance_from_environment();

class SlabSolver final : public Solver {
 public:
  // The halo's width: every particle an owned particle's step reads, directly or through a
  // neighbour's value. Gradient (re), number density (re), viscosity (re) chained, plus twice
  // update1's largest move, which takes the positions from the step's start to where
  // collision, pressure and the gradient see them.
  static constexpr double kHaloRadii = 3.0;
  static constexpr int kRebalanceEvery = 20;       // steps between balance checks
  static constexpr double kRebalanceAbove = 1.05;  // rebalance when max/mean exceeds this
  static constexpr double kWallCost = 0.1;         // a wall's cost in fluid particles

  SlabSolver(const Params& p, const SolverOptions& o, const VariantEntry& inner);
  SlabSolver(const SlabSolver& other);
  void load(const ParticleSet& state) override;
  const ParticleSet& canonical() override;
  void run(Kernel k) override;
  std::optional<Instability> check_stability() const override;
  std::size_t ghost_count() const override;
  std::unique_ptr<Solver> clone() const override;
  void assign(const Solver& other) override;
  std::vector<std::pair<std::string, double>> counters() const override;

 private:
  void refresh();        // sync, rebalance, migrate, halo, load: the once-a-step exchange
  void sync() const;     // owned_ from the inner solver's state
  void rebalance();      // new cuts when the work is uneven
  void migrate();        // owned particles to the rank whose slab holds them now
  void exchange_halo();  // each rank's halo from its neighbours' owned particles
  void load_local();     // owned (id order), then halo (id order), into the inner solver
  slabs::Profile rank_profile(double scale) const;    // this rank's owned particles, weighted
  slabs::Profile cost_profile(double seconds) const;  // every rank's, by measured seconds
  double halo_width() const;

  Params params_;
  std::unique_ptr<Solver> inner_;
  Balance balance_;
  int rank_ = 0, ranks_ = 1;
  std::size_t particles_ = 0;  // in the whole scene
  slabs::Cuts cuts_;
  mutable std::vector<SlabParticle> owned_;  // id order
  std::vector<HaloParticle> halo_;           // id order
  mutable bool inner_ahead_ = false;         // the inner solver holds newer values than owned_
  bool exchanged_ = false;  // the inner solver's set is this instant's: no refresh due
  ParticleSet global_;
  long steps_ = 0;
  // Statistics for counters(): sums over the steps (means are taken there) and times.
  struct Stats {
    double owned = 0, halo = 0, bytes = 0, migrated = 0, exchanges = 0;
    double wait = 0, transfer = 0, setup = 0, compute = 0;
    double rebalances = 0;
  } stats_;
  double compute_since_balance_ = 0;
};

}  // namespace mps
