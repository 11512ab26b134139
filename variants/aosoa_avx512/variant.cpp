// aosoa_avx512: registry entry for the paper's proposed method (baseline code; the kernels
// run only where AVX-512F is available).
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"
#include "variants/common/cpu_features.hpp"

namespace mps {

std::vector<VariantEntry> aosoa_avx512_entries() {
  VariantEntry e{};
  e.info = {"aosoa_avx512", "AoSoA", "OpenMP", "AVX-512F", "fp64",
            "The paper's method: AoS arrays for everything else and, every step after the bucket "
            "build, each bucket's particles relocated in id order into AoSoA blocks of 8 (x8 y8 "
            "z8 positions and velocities, a slot -> particle index, a count; empty slots 0 and "
            "-1); neighbour loops stream the 27 buckets' blocks with aligned AVX-512F loads and "
            "masks; updates mirror into the slots; capacity from the initial state, grown (and "
            "counted) on overflow; OpenMP over particles with the tuning.",
            true};
  e.info.speed_rank = 3;
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &aosoa_avx512::id,
    return make_table_solver<AosoaState>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = avx512f_availability;
  describe_aosoa_sharing(e);
  return {e};
}

}  // namespace mps
