// The interface every variant implements: its own layout, loaded from and stored to the
// canonical state, and one callable function per kernel.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kernels/kernel_table.hpp"
#include "kernels/particles.hpp"
#include "variants/tuning.hpp"

namespace mps {

// What the stability guard found, if anything.
struct Instability {
  static constexpr long many = -1;  // no single particle: a collective failure
  long particle;
  std::string reason;
};

class Solver {
 public:
  virtual ~Solver() = default;
  // Replace the variant's state with a canonical one (id order).
  virtual void load(const ParticleSet& state) = 0;
  // The current state in canonical form; may convert from the variant's layout.
  virtual const ParticleSet& canonical() = 0;
  // Run one kernel once.
  virtual void run(Kernel k) = 0;
  // NaN/Inf in position or velocity, or a speed above the sound speed; cheap, every step.
  virtual std::optional<Instability> check_stability() const = 0;
  virtual std::size_t ghost_count() const = 0;
  // A copy of the whole solver state, and copying one back (kernel benchmarks restore what a
  // kernel wrote between iterations so repeated runs do not drift).
  virtual std::unique_ptr<Solver> clone() const = 0;
  virtual void assign(const Solver& other) = 0;
  // Variant-specific counters worth reporting (e.g. AoSoA bucket overflows), name -> value.
  virtual std::vector<std::pair<std::string, double>> counters() const { return {}; }
};

// Run-time choices a variant is built with.
struct SolverOptions {
  int threads = 1;
  Tuning tuning = kSerialTuning;  // OpenMP schedule of the neighbour loops
  int bucket_capacity = 0;        // AoSoA slots per bucket; 0: from the initial state
  std::string isa;  // dispatched variants: the target by Highway's name ("" the best this CPU runs)
};

struct VariantInfo {
  std::string_view name;
  std::string_view layout;       // AoS, SoA, AoSoA
  std::string_view parallelism;  // serial, OpenMP
  std::string_view isa;          // scalar, AVX-512F
  std::string_view precision;    // fp64
  std::string_view description;  // one line; the techniques are in docs/variants/<family>.md
  bool tunable;                  // takes the OpenMP tunings (else only "none")
  bool affinity = false;         // implements the affinity schedule (else not offered)
  Tuning default_tuning = kDefaultTuning;  // what a tunable variant runs when not told
  // Its place by speed in the committed side-by-side runs (1 the fastest): the sweeps take
  // the fastest this CPU can run.
  int speed_rank = 100;
  // The variants/ folder that builds it (set by the registry); one folder may build several.
  std::string_view family = {};
  // Times every OpenMP parallel region its kernels run (kernels/parallel_region.hpp), so a run
  // records each kernel's serial part.
  bool times_parallel_regions = false;
};

// The tuning a variant runs when none is asked for: "none" for serial ones.
inline Tuning default_tuning_of(const VariantInfo& v) {
  return v.tunable ? v.default_tuning : kSerialTuning;
}

using SolverFactory = std::unique_ptr<Solver> (*)(const Params&, const SolverOptions&);

// Whether this CPU and OS can run a variant; reason says why not.
struct Availability {
  bool available = true;
  std::string reason;
};

struct VariantEntry {
  VariantInfo info;
  SolverFactory make;
  Availability (*availability)();
  // For each kernel: empty when the variant has its own implementation, else what it
  // honestly shares or why it does nothing.
  std::array<std::string_view, kKernelCount> sharing;
  // Variants dispatched at run time (Highway): the targets this CPU runs, best first; null for
  // variants of one instruction set.
  std::vector<std::string> (*targets)() = nullptr;
};

}  // namespace mps
