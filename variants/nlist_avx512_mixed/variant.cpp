// nlist_avx512_mixed: registry entry (baseline code; the kernels run only where AVX-512F is
// available).
#include "variants/common/cpu_features.hpp"
#include "variants/common/list_notes.hpp"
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
  return {table_entry<NlistMixedState, kFunctions>(
      {.name = "nlist_avx512_mixed",
       .layout = "SoA+list",
       .parallelism = "OpenMP",
       .isa = "AVX-512F",
       .precision = "mixed",
       .description =
           "nlist_avx512 with its neighbour walks on 16 float lanes, the state in double.",
       .tunable = true,
       .affinity = true,
       .default_tuning = Tuning{Schedule::affinity, 0},
       .speed_rank = 1},
      avx512f_availability, kFloatPairListNotes,
      {{Kernel::relocate, "in list_build: nlist_avx512's lists (a run builds them in update1)"},
       {Kernel::sort, "nlist_avx512's"},
       {Kernel::list_build, "nlist_avx512's lists, then the float pairs written per list slot"},
       {Kernel::collision,
        "two list slots a step on 16 lanes; also sums the fluid's number density for pressure"},
       {Kernel::pressure,
        "walls' lists only (the fluid's density comes from collision's walk), then the equation "
        "of state"},
       {Kernel::update2, "plain per-particle loop (no intrinsics needed)"},
       {Kernel::pressure_output, "the float pairs, then the same code as pressure"}})};
}

}  // namespace mps
