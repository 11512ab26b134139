// nlist_avx512: registry entry (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cpu_features.hpp"
#include "variants/nlist_avx512/kernels.hpp"

namespace mps {

std::vector<VariantEntry> nlist_avx512_entries() {
  VariantEntry e{};
  e.info = {"nlist_avx512", "SoA+list", "OpenMP", "AVX-512F", "fp64",
            "Beyond the paper. Techniques: the whole state sorted by bucket every step (a stable "
            "counting sort, ghosts last), so the 3 buckets of a row are one contiguous range read "
            "with plain loads; one neighbour list per step (pairs within re + skin, skin = the "
            "bucket margin 0.1 re, rebuilt mid-step when a particle has moved skin/2: the list then "
            "holds every pair the bucket walk finds in range) shared by all neighbour kernels, so "
            "each kernel tests ~1.3 entries per real neighbour instead of ~10 candidates; ghosts "
            "moved to +inf instead of type tests; the pressure gradient in one walk, its in-range "
            "pairs compacted with compress stores; dry walls skipped when the scene asks; 8 "
            "doubles a register, OpenMP over particles with the tuning.",
            true};
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &nlist_avx512::id,
    return make_table_solver<NlistState>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "counting sort of the whole state (histogram serial, moves parallel)";
  e.sharing[index(Kernel::relocate)] = "builds the neighbour list (parallel)";
  e.sharing[index(Kernel::update1)] = "plain per-particle loop (no intrinsics needed)";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop (no intrinsics needed)";
  e.sharing[index(Kernel::pressure_output)] = "same code as pressure";
  return {e};
}

}  // namespace mps
