// soa_avx512: registry entry (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cpu_features.hpp"
#include "variants/soa_avx512/kernels.hpp"

namespace mps {

std::vector<VariantEntry> soa_avx512_entries() {
  VariantEntry e{};
  e.info = {"soa_avx512", "SoA", "OpenMP", "AVX-512F", "fp64",
            "Structure of arrays (x[], y[], z[], u[], ...) with a counting-sort cell list; "
            "neighbour loops in AVX-512F intrinsics, 8 doubles a register: candidate ids loaded "
            "8 at a time from 9 contiguous bucket rows, coordinates gathered, masks for the "
            "cutoff, ghosts, j != i and the tail; OpenMP over particles with the tuning.",
            true};
  e.info.speed_rank = 4;
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &soa_avx512::id,
    return make_table_solver<SoaState>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "serial counting sort";
  e.sharing[index(Kernel::relocate)] = "none: the SoA layout gathers through the cell list";
  e.sharing[index(Kernel::update1)] = "plain per-particle loop (no intrinsics needed)";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop (no intrinsics needed)";
  e.sharing[index(Kernel::pressure_output)] = "same code as pressure";
  return {e};
}

}  // namespace mps
