// nlist_hwy: registry entry (baseline code; the kernels run on the Highway target chosen when a
// solver is made: the best this CPU runs, or the one asked for).
#include "variants/common/hwy_targets.hpp"
#include "variants/common/list_notes.hpp"
#include "variants/common/table_solver.hpp"
#include "variants/nlist_hwy/kernels.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<NlistHwyState> kFunctions = kernel_functions<NlistHwyState>({
    {Kernel::bucket, &nlist_hwy::bucket},
    {Kernel::relocate, &nlist_hwy::relocate},
    {Kernel::viscosity, &nlist_hwy::viscosity},
    {Kernel::update1, &nlist_hwy::update1},
    {Kernel::collision, &nlist_hwy::collision},
    {Kernel::pressure, &nlist_hwy::pressure},
    {Kernel::pressure_gradient, &nlist_hwy::pressure_gradient},
    {Kernel::update2, &nlist_hwy::update2},
});

}  // namespace

std::vector<VariantEntry> nlist_hwy_entries() {
  VariantEntry e = table_entry<NlistHwyState, kFunctions>(
      {.name = "nlist_hwy",
       .layout = "SoA+list",
       .parallelism = "OpenMP",
       .isa = "Highway",
       .precision = "fp64",
       .description = "nlist_avx512's algorithm in Google Highway, every target compiled, one "
                      "chosen at run time.",
       .tunable = true,
       .affinity = true,
       .default_tuning = Tuning{Schedule::affinity, 0},
       .speed_rank = 2,
       .times_parallel_regions = true},
      hwy_availability, kOwnListNotes,
      {{Kernel::sort, "stable counting sort by kind and bucket (walls sorted once)"},
       {Kernel::list_build,
        "padded lists on float vectors, bucket by bucket; a new sort and build once a list can "
        "miss a pair"}});
  e.targets = hwy_target_names;
  return {e};
}

}  // namespace mps
