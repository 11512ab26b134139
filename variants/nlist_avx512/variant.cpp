// nlist_avx512: registry entry (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cpu_features.hpp"
#include "variants/common/table_solver.hpp"
#include "variants/nlist_avx512/kernels.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<NlistState> kFunctions = kernel_functions<NlistState>({
    {Kernel::bucket, &nlist_avx512::bucket},
    {Kernel::relocate, &nlist_avx512::relocate},
    {Kernel::viscosity, &nlist_avx512::viscosity},
    {Kernel::update1, &nlist_avx512::update1},
    {Kernel::collision, &nlist_avx512::collision},
    {Kernel::pressure, &nlist_avx512::pressure},
    {Kernel::pressure_gradient, &nlist_avx512::pressure_gradient},
    {Kernel::update2, &nlist_avx512::update2},
});

}  // namespace

std::vector<VariantEntry> nlist_avx512_entries() {
  VariantEntry e{};
  e.info = {
      "nlist_avx512",
      "SoA+list",
      "OpenMP",
      "AVX-512F",
      "fp64",
      "Beyond the paper: the state sorted by bucket, one padded neighbour list a step, 8 lanes.",
      true};
  // The affinity schedule by default: docs/variants/nlist_avx512.md gives its measurements.
  e.info.affinity = true;
  e.info.speed_rank = 1;
  e.info.default_tuning = Tuning{Schedule::affinity, 0};
  e.make = &table_factory<NlistState, kFunctions, true>;
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "in sort: only at the first step (a run sorts in update1)";
  e.sharing[index(Kernel::relocate)] =
      "in list_build: the first step's build, then the check of update2's moves against the skin";
  e.sharing[index(Kernel::update1)] =
      "in sort: the move is made in the sort's first pass; the lists then built where the fluid is";
  e.sharing[index(Kernel::sort)] =
      "parallel stable counting sort by kind and bucket (walls once; per-thread histograms, "
      "two-level scan)";
  e.sharing[index(Kernel::list_build)] =
      "padded lists on 16 float lanes, bucket by bucket; after a move only the lists that can miss "
      "a pair";
  e.sharing[index(Kernel::collision)] =
      "one lane per particle over the padded lists; also sums the number densities for pressure";
  e.sharing[index(Kernel::pressure)] =
      "in collision: the number densities come from collision's walk; here the equation of state";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop (no intrinsics needed)";
  describe_defaults(e, kFunctions);
  return {e};
}

}  // namespace mps
