// aos_serial: registry entry for the reference solver (textbook AoS, linked-list buckets, serial).
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<AosState> kFunctions = kernel_functions<AosState>({
    {Kernel::bucket, &aos::build_buckets},
    {Kernel::viscosity, &aos_serial::viscosity},
    {Kernel::update1, &aos_serial::update1},
    {Kernel::collision, &aos_serial::collision},
    {Kernel::pressure, &aos_serial::pressure},
    {Kernel::pressure_gradient, &aos_serial::pressure_gradient},
    {Kernel::update2, &aos_serial::update2},
});

}  // namespace

std::vector<VariantEntry> aos_serial_entries() {
  return {table_entry<AosState, kFunctions>(
      {.name = "aos_serial",
       .layout = "AoS",
       .parallelism = "serial",
       .isa = "scalar",
       .precision = "fp64",
       .description =
           "Reference: the textbook's EMPS code as it is, AoS, linked-list buckets, one thread.",
       .tunable = false,
       .speed_rank = 6},
      runs_everywhere,
      {{Kernel::relocate, "none: the AoS layout walks the linked lists directly"}})};
}

}  // namespace mps
