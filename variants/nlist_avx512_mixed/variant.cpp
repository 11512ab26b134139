// nlist_avx512_mixed: registry entry (baseline code; the kernels run only where AVX-512F is
// available).
#include "variants/common/cpu_features.hpp"
#include "variants/common/table_solver.hpp"
#include "variants/nlist_avx512/kernels.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<NlistMixedState> kFunctions = kernel_functions<NlistMixedState>({
    {Kernel::bucket, &nlist_avx512_mixed::bucket},
    {Kernel::relocate, [](NlistMixedState& s) { nlist_avx512::relocate(s); }},
    {Kernel::viscosity, &nlist_avx512_mixed::viscosity},
    {Kernel::update1, &nlist_avx512_mixed::update1},
    {Kernel::collision, &nlist_avx512_mixed::collision},
    {Kernel::pressure, &nlist_avx512_mixed::pressure},
    {Kernel::pressure_gradient, &nlist_avx512_mixed::pressure_gradient},
    {Kernel::update2, &nlist_avx512_mixed::update2},
});

}  // namespace

std::vector<VariantEntry> nlist_avx512_mixed_entries() {
  VariantEntry e{};
  e.info = {"nlist_avx512_mixed",
            "SoA+list",
            "OpenMP",
            "AVX-512F",
            "mixed",
            "nlist_avx512 with its neighbour walks on 16 float lanes, the state in double.",
            true};
  e.info.affinity = true;
  e.info.speed_rank = 1;
  e.info.default_tuning = Tuning{Schedule::affinity, 0};
  e.make = &table_factory<NlistMixedState, kFunctions, true>;
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "in sort: only at the first step (a run sorts in update1)";
  e.sharing[index(Kernel::relocate)] =
      "in list_build: nlist_avx512's lists (a run builds them in update1)";
  e.sharing[index(Kernel::update1)] =
      "in sort: the move is made in the sort's first pass; the lists and float pairs then built";
  e.sharing[index(Kernel::sort)] = "nlist_avx512's";
  e.sharing[index(Kernel::list_build)] =
      "nlist_avx512's lists, then the float pairs written per list slot";
  e.sharing[index(Kernel::collision)] =
      "two list slots a step on 16 lanes; also sums the fluid's number density for pressure";
  e.sharing[index(Kernel::pressure)] =
      "walls' lists only (the fluid's density comes from collision's walk), then the equation of "
      "state";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop (no intrinsics needed)";
  e.sharing[index(Kernel::pressure_output)] = "the float pairs, then the same code as pressure";
  describe_defaults(e, kFunctions);
  return {e};
}

}  // namespace mps
