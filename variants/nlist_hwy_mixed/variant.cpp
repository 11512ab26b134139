// nlist_hwy_mixed: registry entry (baseline code; the walks run on the Highway target chosen
// when a solver is made, as nlist_hwy's).
#include "variants/common/hwy_targets.hpp"
#include "variants/common/list_notes.hpp"
#include "variants/common/table_solver.hpp"
#include "variants/nlist_hwy/kernels.hpp"
#include "variants/nlist_hwy_mixed/kernels.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<NlistHwyMixedState> kFunctions = kernel_functions<NlistHwyMixedState>({
    {Kernel::bucket, &nlist_hwy_mixed::bucket},
    {Kernel::relocate, [](NlistHwyMixedState& s) { nlist_hwy::relocate(s); }},
    {Kernel::viscosity, &nlist_hwy_mixed::viscosity},
    {Kernel::update1, &nlist_hwy_mixed::update1},
    {Kernel::collision, &nlist_hwy_mixed::collision},
    {Kernel::pressure, &nlist_hwy_mixed::pressure},
    {Kernel::pressure_gradient, &nlist_hwy_mixed::pressure_gradient},
    {Kernel::update2, &nlist_hwy_mixed::update2},
});

}  // namespace

std::vector<VariantEntry> nlist_hwy_mixed_entries() {
  VariantEntry e = table_entry<NlistHwyMixedState, kFunctions>(
      {.name = "nlist_hwy_mixed",
       .layout = "SoA+list",
       .parallelism = "OpenMP",
       .isa = "Highway",
       .precision = "mixed",
       .description = "nlist_hwy with its neighbour walks on float lanes, the state in double.",
       .tunable = true,
       .affinity = true,
       .default_tuning = Tuning{Schedule::affinity, 0},
       .speed_rank = 2},
      hwy_availability, kFloatPairListNotes,
      {{Kernel::relocate, "in list_build: nlist_hwy's lists (a run builds them in update1)"},
       {Kernel::sort, "nlist_hwy's"},
       {Kernel::list_build, "nlist_hwy's lists, then the float pairs written per list slot"},
       {Kernel::collision,
        "two list slots a step on float lanes; also sums the number densities for pressure"},
       {Kernel::pressure,
        "in collision: the fluid's densities come from collision's walk (its float walk "
        "otherwise)"},
       {Kernel::update2, "nlist_hwy's (double)"}});
  e.targets = hwy_target_names;
  return {e};
}

}  // namespace mps
