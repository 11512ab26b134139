// aos_omp: registry entry for the paper's "loop parallel only" method (textbook AoS + OpenMP).
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<AosState> kFunctions = kernel_functions<AosState>({
    {Kernel::bucket, &aos::build_buckets},
    {Kernel::viscosity, &aos_omp::viscosity},
    {Kernel::update1, &aos_omp::update1},
    {Kernel::collision, &aos_omp::collision},
    {Kernel::pressure, &aos_omp::pressure},
    {Kernel::pressure_gradient, &aos_omp::pressure_gradient},
    {Kernel::update2, &aos_omp::update2},
});

}  // namespace

std::vector<VariantEntry> aos_omp_entries() {
  return {table_entry<AosState, kFunctions>(
      {.name = "aos_omp",
       .layout = "AoS",
       .parallelism = "OpenMP",
       .isa = "scalar",
       .precision = "fp64",
       .description =
           "The paper's loop-parallel-only method: the textbook AoS code under omp parallel for.",
       .tunable = true,
       .speed_rank = 5},
      runs_everywhere,
      {{Kernel::bucket, "serial, as in the textbook: a serial fraction"},
       {Kernel::relocate, "none: the AoS layout walks the linked lists directly"}})};
}

}  // namespace mps
