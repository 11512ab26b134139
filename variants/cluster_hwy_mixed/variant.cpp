// cluster_hwy_mixed: registry entry (baseline code; the walks run on the Highway target chosen
// when a solver is made, as cluster_hwy's).
#include "variants/cluster_hwy_mixed/kernels.hpp"
#include "variants/common/hwy_targets.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<ClusterHwyMixedState> kFunctions =
    kernel_functions<ClusterHwyMixedState>({
        {Kernel::bucket, &cluster_hwy_mixed::bucket},
        {Kernel::relocate, &cluster_hwy_mixed::relocate},
        {Kernel::viscosity, &cluster_hwy_mixed::viscosity},
        {Kernel::update1, &cluster_hwy_mixed::update1},
        {Kernel::collision, &cluster_hwy_mixed::collision},
        {Kernel::pressure, &cluster_hwy_mixed::pressure},
        {Kernel::pressure_gradient, &cluster_hwy_mixed::pressure_gradient},
        {Kernel::update2, &cluster_hwy_mixed::update2},
    });

}  // namespace

std::vector<VariantEntry> cluster_hwy_mixed_entries() {
  VariantEntry e = table_entry<ClusterHwyMixedState, kFunctions>(
      {.name = "cluster_hwy_mixed",
       .layout = "SoA+cluster list",
       .parallelism = "OpenMP",
       .isa = "Highway",
       .precision = "mixed",
       .description = "cluster_hwy with its pair terms on float lanes, two j-clusters a vector; "
                      "sums in double.",
       .tunable = true,
       .default_tuning = Tuning{Schedule::dynamic, 1}},
      hwy_availability,
      {{Kernel::bucket, "cluster_hwy's (the sort only at the first step)"},
       {Kernel::relocate, "cluster_hwy's list build after a sort, else its check"},
       {Kernel::update1, "cluster_hwy's (double)"},
       {Kernel::pressure,
        "the densities collision's float walk summed; nlist_hwy's equation "
        "of state"},
       {Kernel::update2, "cluster_hwy's (double)"},
       {Kernel::sort, "nlist_hwy's stable counting sort, when the list is rebuilt"},
       {Kernel::list_build, "cluster_hwy's clusters and half list"}});
  e.targets = hwy_target_names;
  return {e};
}

}  // namespace mps
