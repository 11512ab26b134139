// cluster_hwy: registry entry (baseline code; the kernels run on the Highway target chosen when a
// solver is made: the best this CPU runs, or the one asked for).
#include "variants/cluster_hwy/kernels.hpp"
#include "variants/common/hwy_targets.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<ClusterHwyState> kFunctions = kernel_functions<ClusterHwyState>({
    {Kernel::bucket, &cluster_hwy::bucket},
    {Kernel::relocate, &cluster_hwy::relocate},
    {Kernel::viscosity, &cluster_hwy::viscosity},
    {Kernel::update1, &cluster_hwy::update1},
    {Kernel::collision, &cluster_hwy::collision},
    {Kernel::pressure, &cluster_hwy::pressure},
    {Kernel::pressure_gradient, &cluster_hwy::pressure_gradient},
    {Kernel::update2, &cluster_hwy::update2},
});

}  // namespace

std::vector<VariantEntry> cluster_hwy_entries() {
  VariantEntry e = table_entry<ClusterHwyState, kFunctions>(
      {.name = "cluster_hwy",
       .layout = "SoA+cluster list",
       .parallelism = "OpenMP",
       .isa = "Highway",
       .precision = "fp64",
       .description =
           "Clusters of 4 (GROMACS nbnxm cluster pairs): a half list with a buffer, each "
           "pair once, no gathers.",
       .tunable = true,
       .default_tuning = Tuning{Schedule::dynamic, 1}},
      hwy_availability,
      {{Kernel::bucket, "the sort only at the first step; afterwards with each list rebuild"},
       {Kernel::relocate, "the list's build after a sort, else its check against the moves"},
       {Kernel::pressure, "the densities collision summed; nlist_hwy's equation of state"},
       {Kernel::update2, "nlist_hwy's code (the same sorted arrays)"},
       {Kernel::sort, "nlist_hwy's stable counting sort, when the list is rebuilt"},
       {Kernel::list_build,
        "clusters of 4 along each row of buckets, a half list pruned by pair distance within "
        "re + buffer; rebuilt once a particle may have moved half the buffer"}});
  e.targets = hwy_target_names;
  return {e};
}

}  // namespace mps
