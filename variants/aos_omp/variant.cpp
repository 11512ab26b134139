// aos_omp: registry entry for the paper's "loop parallel only" method (textbook AoS + OpenMP).
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/table_solver.hpp"

namespace mps {

std::vector<VariantEntry> aos_omp_entries() {
  VariantEntry e{};
  e.info = {"aos_omp", "AoS", "OpenMP", "scalar", "fp64",
            "The paper's loop-parallel-only method: the textbook AoS data and linked-list "
            "buckets, every particle loop under omp parallel for; neighbour loops take the "
            "tuning's schedule, update loops are static.",
            true};
  e.info.speed_rank = 5;
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &aos_omp::id,
    return make_table_solver<AosState>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = [] { return Availability{}; };
  e.sharing[index(Kernel::bucket)] = "serial, as in the textbook: a serial fraction";
  e.sharing[index(Kernel::relocate)] = "none: the AoS layout walks the linked lists directly";
  e.sharing[index(Kernel::pressure_output)] = "same code as pressure";
  return {e};
}

}  // namespace mps
