// nlist_avx512: registry entry (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cpu_features.hpp"
#include "variants/common/list_notes.hpp"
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
  // The affinity schedule by default: docs/variants/nlist_avx512.md gives its measurements.
  return {table_entry<NlistState, kFunctions>(
      {.name = "nlist_avx512",
       .layout = "SoA+list",
       .parallelism = "OpenMP",
       .isa = "AVX-512F",
       .precision = "fp64",
       .description = "Beyond the paper: the state sorted by bucket, one padded neighbour list a "
                      "step, 8 lanes.",
       .tunable = true,
       .affinity = true,
       .default_tuning = Tuning{Schedule::affinity, 0},
       .speed_rank = 1},
      avx512f_availability, kOwnListNotes,
      {{Kernel::sort,
        "parallel stable counting sort by kind and bucket (walls once; per-thread histograms, "
        "two-level scan)"},
       {Kernel::list_build,
        "padded lists on 16 float lanes, bucket by bucket; after a move only the lists that can "
        "miss a pair"},
       {Kernel::update2, "plain per-particle loop (no intrinsics needed)"}})};
}

}  // namespace mps
