// nlist_hwy_mpi: registry entry of the hybrid MPI + OpenMP variant, nlist_hwy's kernels inside
// each rank (docs/variants/nlist_hwy_mpi.md).
#include "variants/common/hwy_targets.hpp"
#include "variants/common/mpi_world.hpp"
#include "variants/nlist_hwy_mpi/slab_solver.hpp"
#include "variants/registry.hpp"

namespace mps {

namespace {

constexpr std::string_view kInner = "nlist_hwy";

const VariantEntry& inner_entry() {
  const VariantEntry* e = find_variant(kInner);
  if (!e) throw std::logic_error("nlist_hwy_mpi: its inner variant nlist_hwy is not built");
  return *e;
}

std::unique_ptr<Solver> make_slab_solver(const Params& p, const SolverOptions& o) {
  return std::make_unique<SlabSolver>(p, o, inner_entry());
}

Availability slab_availability() {
  if (!mpi::built_with_mpi())
    return {false,
            "built without MPI (Open MPI's libopenmpi-dev not found, or cmake -DMPS_MPI=OFF)"};
  return inner_entry().availability();
}

}  // namespace

std::vector<VariantEntry> nlist_hwy_mpi_entries() {
  VariantEntry e{};
  e.info = {.name = "nlist_hwy_mpi",
            .layout = "SoA+list",
            .parallelism = "MPI+OpenMP",
            .isa = "Highway",
            .precision = "fp64",
            .description =
                "nlist_hwy in MPI ranks owning slabs along x: a 3 re halo once a "
                "step, migration, rebalancing.",
            .tunable = true,
            .affinity = true,
            .default_tuning = Tuning{Schedule::affinity, 0},
            .speed_rank = 50,
            .times_parallel_regions = true};
  e.make = &make_slab_solver;
  e.availability = &slab_availability;
  for (const auto& k : kKernels)
    e.sharing[index(k.id)] = k.id == Kernel::exchange
                                 ? "the halo exchange, migration and the rank's reload, once a step"
                                 : "nlist_hwy's, on the rank's particles and its halo";
  e.targets = hwy_target_names;
  return {e};
}

}  // namespace mps
