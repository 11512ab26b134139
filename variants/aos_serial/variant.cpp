// aos_serial: registry entry for the reference solver (textbook AoS, linked-list buckets, serial).
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

std::vector<VariantEntry> aos_serial_entries() {
  VariantEntry e{};
  e.info = {"aos_serial", "AoS", "serial", "scalar", "fp64",
            "Reference: the textbook's EMPS code ported as it is; AoS Pos[3i+k], linked-list "
            "buckets walked in z, y, x order, double precision, one thread.",
            false};
  e.info.speed_rank = 6;
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &aos_serial::id,
    return make_table_solver<AosState>(p, o, false, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = [] { return Availability{}; };
  e.sharing[index(Kernel::relocate)] = "none: the AoS layout walks the linked lists directly";
  e.sharing[index(Kernel::pressure_output)] = "same code as pressure";
  return {e};
}

}  // namespace mps
