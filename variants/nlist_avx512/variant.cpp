// nlist_avx512: registry entry (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cpu_features.hpp"
#include "variants/nlist_avx512/kernels.hpp"

namespace mps {

std::vector<VariantEntry> nlist_avx512_entries() {
  VariantEntry e{};
  e.info = {"nlist_avx512", "SoA+list", "OpenMP", "AVX-512F", "fp64",
            "Beyond the paper. Techniques: the state sorted by kind and bucket (a stable parallel "
            "counting sort, walls first, ghosts last), so the 3 buckets of a row are one contiguous "
            "range read with plain loads; walls never move, so they are sorted once and each step "
            "sorts only the fluid, the wall-wall part of a wall's number density is summed once and "
            "walls have no lists: collision's walk over the fluid's lists adds each fluid-wall "
            "pair to the wall (compress-stored into a per-thread buffer, added as 2^-48 integers: "
            "the same sums for any thread count or schedule); one neighbour list per step shared by all "
            "neighbour kernels, sorted for and built where the particles are after update1, so "
            "collision, pressure and the gradient see exactly the positions it was built at and the "
            "next step's viscosity sees them moved by update2's a dt^2 only: the skin is 0.02 re, "
            "not a step's travel (when a particle has moved skin/2, only the lists that can miss a "
            "pair are rebuilt: those with d_i + max d >= skin); collision's walk also sums the "
            "fluid's number density for pressure (the same positions), so pressure walks nothing; lists built on 16 float lanes from coordinates relative to the domain "
            "with a radius widened by the rounding bound, bucket by bucket (one candidate load "
            "serves a whole bucket: its 18 rows copied into one run first), with compress stores, each thread a range of equal work; lists "
            "padded (ELLPACK) so each kernel runs 8 particles a step, one per lane, with no "
            "reduction or loop exit per particle; 1/r from a refined reciprocal square root "
            "(rsqrt14 + 2 Newton steps, within 4 ulp), no square root or division; the pressure "
            "gradient's minimum and sums in one walk (sum P_j d q - Pmin sum d q); ghosts at +inf "
            "instead of type tests; dry walls skipped when the scene asks; 8 doubles a register, "
            "OpenMP over groups of 8 particles with the tuning; by default the affinity schedule: "
            "each thread the same share of the particles (equal list work, from each list build) in "
            "the sort, the list build, every walk and the updates, so a core mostly reads what it "
            "wrote itself, each share taken in chunks and the others' last chunks stolen.",
            true};
  // Measured side by side (results/20261215-vm-issue7-affinity): the same at 1 thread, about
  // 6 % faster at 2 (efficiency 0.96 against 0.91 over the medians).
  e.info.affinity = true;
  e.info.speed_rank = 1;
  e.info.default_tuning = Tuning{Schedule::affinity, 0};
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &nlist_avx512::id,
    return make_table_solver<NlistState>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "parallel stable counting sort of the fluid and ghosts (walls sorted once; per-thread histograms, two-level scan); in a run only at the first step: update1 sorts";
  e.sharing[index(Kernel::relocate)] = "builds the padded neighbour lists (parallel); in a run only at the first step: update1 builds them, relocate checks update2's moves against the skin";
  e.sharing[index(Kernel::update1)] = "plain per-particle loop, then the sort and the list build (parallel) where the fluid now is";
  e.sharing[index(Kernel::collision)] = "one lane per particle over the padded lists; also sums the number densities for pressure (the fluid's, and each wall's fluid part, per thread in fixed point)";
  e.sharing[index(Kernel::pressure)] = "the equation of state on collision's densities (its walk without collision when collision did not run on these positions)";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop (no intrinsics needed)";
  e.sharing[index(Kernel::pressure_output)] = "same code as pressure";
  return {e};
}

}  // namespace mps
