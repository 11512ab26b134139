// nlist_hwy_mixed: registry entry (baseline code; the walks run on the Highway target chosen
// when a solver is made, as nlist_hwy's).
#include "variants/common/hwy_targets.hpp"
#include "variants/nlist_hwy_mixed/kernels.hpp"

namespace mps {

std::vector<VariantEntry> nlist_hwy_mixed_entries() {
  VariantEntry e{};
  e.info = {"nlist_hwy_mixed", "SoA+list", "OpenMP", "Highway", "mixed",
            "nlist_hwy in mixed precision, as nlist_avx512_mixed is nlist_avx512's: the same double "
            "state, sort, lists, updates, equation of state and target choice (its techniques all "
            "apply); the neighbour walks read float copies of what they gather, two values to a "
            "64-bit element ((x, y), (z, w), (u, v), (z, P): on AVX2 and AVX-512 one 64-bit load or "
            "gather lane brings two values, so a list slot costs viscosity 3 gathers instead of 6 and "
            "the pressure gradient 2 instead of 4), and walk two list slots a step on float "
            "vectors as wide as the double ones (the halves folded at the end); coordinates "
            "relative to the domain's corner, rounded once from double; 1/r on AVX-512 from "
            "rsqrt14 and one Newton step (within 4 ulp of float), elsewhere a correctly rounded "
            "float square root and division (the same bits on SSSE3, SSE4 and AVX2; SCALAR walks one slot "
            "a step, so its sums run in another order); the "
            "pressure gradient sums (P_j - P_i) d q to spare float cancellation; sums folded, the "
            "equation of state and every per-particle result in double; the walls' number "
            "densities in nlist_hwy's fixed point from the float weights.",
            true};
  e.info.affinity = true;
  e.info.speed_rank = 2;
  e.info.default_tuning = Tuning{Schedule::affinity, 0};
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &nlist_hwy_mixed::id,
    return make_table_solver<NlistHwyMixedState>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  set_hwy_availability(e);
  e.sharing[index(Kernel::bucket)] = "nlist_hwy's sort (in a run only at the first step: update1 sorts), then the float pairs";
  e.sharing[index(Kernel::relocate)] = "nlist_hwy's padded neighbour lists (in a run only at the first step: update1 builds them)";
  e.sharing[index(Kernel::update1)] = "nlist_hwy's move, sort and list build, then the float pairs";
  e.sharing[index(Kernel::collision)] = "two list slots a step on float lanes; also sums the number densities for pressure (the fluid's, and each wall's fluid part in fixed point)";
  e.sharing[index(Kernel::pressure)] = "nlist_hwy's equation of state on collision's densities (its float walk without collision when collision did not run on these positions)";
  e.sharing[index(Kernel::update2)] = "nlist_hwy's (double)";
  e.sharing[index(Kernel::pressure_output)] = "same code as pressure";
  return {e};
}

}  // namespace mps
