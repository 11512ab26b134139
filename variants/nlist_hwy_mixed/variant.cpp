// nlist_hwy_mixed: registry entry (baseline code; the walks run on the Highway target chosen
// when a solver is made, as nlist_hwy's).
#include "variants/common/hwy_targets.hpp"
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
  VariantEntry e{};
  e.info = {"nlist_hwy_mixed",
            "SoA+list",
            "OpenMP",
            "Highway",
            "mixed",
            "nlist_hwy with its neighbour walks on float lanes, the state in double.",
            true};
  e.info.affinity = true;
  e.info.speed_rank = 2;
  e.info.default_tuning = Tuning{Schedule::affinity, 0};
  e.make = &table_factory<NlistHwyMixedState, kFunctions, true>;
  set_hwy_availability(e);
  e.sharing[index(Kernel::bucket)] = "in sort: only at the first step (a run sorts in update1)";
  e.sharing[index(Kernel::relocate)] =
      "in list_build: nlist_hwy's lists (a run builds them in update1)";
  e.sharing[index(Kernel::update1)] =
      "in sort: the move is made in the sort's first pass; the lists and float pairs then built";
  e.sharing[index(Kernel::sort)] = "nlist_hwy's";
  e.sharing[index(Kernel::list_build)] =
      "nlist_hwy's lists, then the float pairs written per list slot";
  e.sharing[index(Kernel::collision)] =
      "two list slots a step on float lanes; also sums the number densities for pressure";
  e.sharing[index(Kernel::pressure)] =
      "in collision: the fluid's densities come from collision's walk (its float walk otherwise)";
  e.sharing[index(Kernel::update2)] = "nlist_hwy's (double)";
  describe_defaults(e, kFunctions);
  return {e};
}

}  // namespace mps
