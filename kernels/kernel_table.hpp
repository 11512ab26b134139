// The one table of MPS kernels: ids, names, textbook names and cost models.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace mps {

// Which particles a kernel's outer loop does work for. non_ghost_wet: non-ghost particles less
// the dry walls when the scene skips them (kernels/dry_walls.hpp).
enum class Targets { all_particles, non_ghost, non_ghost_wet, fluid };

// Which radius bounds the neighbour loop (none for per-particle kernels).
enum class Radius { none, effective, collision };

// Cost model of one kernel call. Counts come from the state (particles of each kind,
// candidate pairs scanned in the 27 buckets, pairs inside the radius); the harness turns
// them into rates. Flops count +,-,*,/ and sqrt as one each, as in the scalar reference.
struct CostModel {
  Targets targets;
  Radius radius;
  int neighbour_passes;        // sweeps over the 27-bucket candidates per target particle
  double flops_per_candidate;  // distance test: 3 sub, 3 mul, 2 add, the separation floor's max
  double flops_per_pair;       // work for a pair inside the radius
  double flops_per_particle;   // per target particle outside the neighbour loop
  double bytes_per_candidate;  // data read per candidate (no cache reuse assumed)
  double bytes_per_particle;   // data read and written per target particle
};

// X(id, textbook name, targets, radius, passes, flops/candidate, flops/pair,
//   flops/particle, bytes/candidate, bytes/particle)
// The time step runs them in table order; relocate copies each bucket's particles into the
// AoSoA blocks (a no-op for layouts that have none); pressure_output is the textbook's second
// MkPrs, run only on steps that write output.
#define MPS_KERNELS(X)                                                      \
  X(bucket, "MkBkt", non_ghost, none, 0, 0, 0, 9, 0, 52)                    \
  X(relocate, "paper Fig. 3", non_ghost, none, 0, 0, 0, 0, 0, 104)          \
  X(viscosity, "VscTrm", fluid, effective, 1, 9, 12, 6, 52, 72)             \
  X(update1, "UpPcl1", fluid, none, 0, 0, 0, 12, 0, 124)                    \
  X(collision, "ChkCol", fluid, collision, 1, 9, 20, 0, 52, 72)             \
  X(pressure, "MkPrs", non_ghost_wet, effective, 1, 9, 3, 4, 28, 36)        \
  X(pressure_gradient, "PrsGrdTrm", fluid, effective, 2, 18, 12, 6, 72, 64) \
  X(update2, "UpPcl2", fluid, none, 0, 0, 0, 15, 0, 124)                    \
  X(pressure_output, "MkPrs", non_ghost_wet, effective, 1, 9, 3, 4, 28, 36)

// Phases: rows of the same table for work a layout does inside a kernel's call, timed in
// rows of their own (kernels/phase.hpp) so that every kernel's row means the same work in
// every variant. sort: a layout's reordering of its particles by bucket (read and written:
// positions, velocities, accelerations, pressure, type, id, key); list_build: its neighbour
// lists (a float distance test a candidate, 12 bytes of coordinates read, the index
// written); exchange: a hybrid MPI variant's once-a-step halo exchange and migration with its
// packing and the rank's reload (no cost model: its bytes are the variant's counters). A variant
// that does none of them leaves them at zero; none is called by the step.
#define MPS_PHASES(X)                                      \
  X(sort, "-", non_ghost, none, 0, 0, 0, 0, 0, 184)        \
  X(list_build, "-", fluid, effective, 1, 9, 0, 0, 12, 24) \
  X(exchange, "-", non_ghost, none, 0, 0, 0, 0, 0, 0)

enum class Kernel : int {
#define MPS_KERNEL_ENUM(id, ...) id,
  MPS_KERNELS(MPS_KERNEL_ENUM) MPS_PHASES(MPS_KERNEL_ENUM)
#undef MPS_KERNEL_ENUM
};

struct KernelInfo {
  Kernel id;
  std::string_view name;
  std::string_view textbook_name;
  CostModel cost;
  bool phase;  // timed inside another kernel's call, never called by the step
};

inline constexpr std::array kKernels = {
#define MPS_KERNEL_INFO(id, tb, tg, rad, passes, fc, fp, fpp, bc, bp) \
  KernelInfo{Kernel::id, #id, tb,                                     \
             CostModel{Targets::tg, Radius::rad, passes, fc, fp, fpp, bc, bp}, false},
#define MPS_PHASE_INFO(id, tb, tg, rad, passes, fc, fp, fpp, bc, bp) \
  KernelInfo{Kernel::id, #id, tb,                                    \
             CostModel{Targets::tg, Radius::rad, passes, fc, fp, fpp, bc, bp}, true},
    MPS_KERNELS(MPS_KERNEL_INFO) MPS_PHASES(MPS_PHASE_INFO)
#undef MPS_PHASE_INFO
#undef MPS_KERNEL_INFO
};

inline constexpr std::size_t kKernelCount = kKernels.size();

// Declares void NAME(State& s) for every kernel of the table (MPS_KERNELS(MPS_DECLARE_KERNEL)),
// State being an alias in the namespace it is used in: a variant's kernels.hpp declares its
// kernels from the one table instead of a list of its own. Its kernel files define those it
// has code for, and its kernel table (variant.cpp) names them; the rest are TableSolver's
// defaults, declared but never referenced.
#define MPS_DECLARE_KERNEL(id, ...) void id(State& s);

constexpr const KernelInfo& info(Kernel k) {
  return kKernels[static_cast<std::size_t>(k)];
}
constexpr std::string_view name(Kernel k) {
  return info(k).name;
}
constexpr std::size_t index(Kernel k) {
  return static_cast<std::size_t>(k);
}

// The kernels of one time step, in the order of docs/physics.md.
inline constexpr std::array kStepKernels = {
    Kernel::bucket,    Kernel::relocate, Kernel::viscosity,         Kernel::update1,
    Kernel::collision, Kernel::pressure, Kernel::pressure_gradient, Kernel::update2};

}  // namespace mps
