// nlist_hwy: registry entry (baseline code; the kernels run on the Highway target chosen when a
// solver is made: the best this CPU runs, or the one asked for).
#include "variants/common/hwy_targets.hpp"
#include "variants/nlist_hwy/kernels.hpp"

namespace mps {

std::vector<VariantEntry> nlist_hwy_entries() {
  VariantEntry e{};
  e.info = {"nlist_hwy", "SoA+list", "OpenMP", "Highway", "fp64",
            "nlist_avx512's algorithm written once in Google Highway ops and compiled for every "
            "target (x86-64: AVX3_DL, AVX3 (AVX-512), AVX2, SSE4, SSSE3 and SCALAR; Arm: NEON and "
            "SVE), the target chosen at run time (--isa or MPS_ISA forces a lower one). Techniques: "
            "the state sorted by kind and bucket each step (walls once), so the 3 buckets of a row "
            "are one contiguous range; one neighbour list per step, built where the particles are "
            "after update1, shared by every neighbour kernel (skin 0.02 re; a particle moved "
            "skin/2 makes a new sort and build); lists built on float vectors from coordinates "
            "relative to the domain with a radius widened by the rounding bound, a bucket's 18 rows "
            "copied into one run and its members tested together, compressed in registers on "
            "AVX-512; lists padded (ELLPACK, groups of 8) and walked a vector of particles at a "
            "time, one lane each, neighbours gathered (masked gathers with 32-bit indices on "
            "AVX-512, where a gather costs by the lanes it loads; on AVX2 four loads, faster than AMD's "
            "vgatherdpd); walls have no lists: their "
            "wall-wall density is summed once and collision's walk over the fluid's lists adds each "
            "fluid-wall pair to its wall as 2^-48 integers (the same sums for any thread count or "
            "schedule), and sums the fluid's number density for pressure, which walks nothing; the "
            "pressure gradient's minimum and sums in one walk; 1/r on AVX-512 from rsqrt14 and two "
            "Newton steps (as nlist_avx512), elsewhere from a correctly rounded square root and "
            "division, no fused multiply-adds, so every target below AVX-512 gives the same bits; "
            "ghosts at +inf instead of type tests; by default the affinity schedule (each thread the "
            "same share of the groups in every kernel).",
            true};
  e.info.affinity = true;
  e.info.speed_rank = 2;
  e.info.default_tuning = Tuning{Schedule::affinity, 0};
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &nlist_hwy::id,
    return make_table_solver<NlistHwyState>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  set_hwy_availability(e);
  e.sharing[index(Kernel::bucket)] = "stable counting sort of the fluid and ghosts (walls sorted once); in a run only at the first step: update1 sorts";
  e.sharing[index(Kernel::relocate)] = "builds the padded neighbour lists; in a run only at the first step: update1 builds them, relocate checks update2's moves against the skin";
  e.sharing[index(Kernel::update1)] = "the move in the sort's first pass, then the sort and the list build where the fluid now is";
  e.sharing[index(Kernel::collision)] = "one lane per particle over the padded lists; also sums the number densities for pressure (the fluid's, and each wall's fluid part, per thread in fixed point)";
  e.sharing[index(Kernel::pressure)] = "the equation of state on collision's densities (its walk without collision when collision did not run on these positions)";
  e.sharing[index(Kernel::pressure_output)] = "same code as pressure";
  return {e};
}

}  // namespace mps
