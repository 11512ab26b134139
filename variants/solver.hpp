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
};

// Run-time choices a variant is built with.
struct SolverOptions {
  int threads = 1;
  std::string tuning;  // OpenMP schedule of the neighbour loops, e.g. "dynamic,64"
};

struct VariantInfo {
  std::string_view name;
  std::string_view layout;       // AoS, SoA, AoSoA
  std::string_view parallelism;  // serial, OpenMP
  std::string_view isa;          // scalar, AVX-512F
  std::string_view precision;    // fp64
  std::string_view description;
};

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
  // For each kernel, the kernel whose implementation it honestly reuses (or itself).
  std::array<Kernel, kKernelCount> implemented_by;
};

}  // namespace mps
