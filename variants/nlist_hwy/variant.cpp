// nlist_hwy: registry entry (baseline code; the kernels run on the Highway target chosen when a
// solver is made: the best this CPU runs, or the one asked for).
#include "variants/common/hwy_targets.hpp"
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
  VariantEntry e{};
  e.info = {
      "nlist_hwy",
      "SoA+list",
      "OpenMP",
      "Highway",
      "fp64",
      "nlist_avx512's algorithm in Google Highway, every target compiled, one chosen at run time.",
      true};
  e.info.affinity = true;
  e.info.speed_rank = 2;
  e.info.default_tuning = Tuning{Schedule::affinity, 0};
  e.make = &table_factory<NlistHwyState, kFunctions, true>;
  set_hwy_availability(e);
  e.sharing[index(Kernel::bucket)] = "in sort: only at the first step (a run sorts in update1)";
  e.sharing[index(Kernel::relocate)] =
      "in list_build: the first step's build, then the check of update2's moves against the skin";
  e.sharing[index(Kernel::update1)] =
      "in sort: the move is made in the sort's first pass; the lists then built where the fluid is";
  e.sharing[index(Kernel::sort)] = "stable counting sort by kind and bucket (walls sorted once)";
  e.sharing[index(Kernel::list_build)] =
      "padded lists on float vectors, bucket by bucket; a new sort and build once a list can miss "
      "a pair";
  e.sharing[index(Kernel::collision)] =
      "one lane per particle over the padded lists; also sums the number densities for pressure";
  e.sharing[index(Kernel::pressure)] =
      "in collision: the number densities come from collision's walk; here the equation of state";
  describe_defaults(e, kFunctions);
  return {e};
}

}  // namespace mps
