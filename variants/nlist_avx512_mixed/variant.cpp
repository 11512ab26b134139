// nlist_avx512_mixed: registry entry (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cpu_features.hpp"
#include "variants/nlist_avx512_mixed/kernels.hpp"

namespace mps {

std::vector<VariantEntry> nlist_avx512_mixed_entries() {
  VariantEntry e{};
  e.info = {"nlist_avx512_mixed", "SoA+list", "OpenMP", "AVX-512F", "mixed",
            "nlist_avx512 in mixed precision: the same double state, sort, lists and updates (its "
            "techniques all apply); the neighbour walks gather float copies of what they read, two "
            "values to a 64-bit element ((x, y), (z, w), (u, v), (z, P): one gather of 8 fetches "
            "two values of 8 neighbours, so a list slot costs viscosity 3 gathers instead of 6 and "
            "the pressure gradient 2 instead of 4), and walk two list slots a step on 16 float "
            "lanes (the two halves folded at the end); coordinates relative to the domain's corner, "
            "rounded once from double (accurate to 2^-24 of the domain's extent); 1/r from "
            "vrsqrt14ps and one Newton step (within 4 ulp of float); the pressure gradient sums "
            "(P_j - P_i) d q to spare float cancellation; sums folded, the equation of state and "
            "every per-particle result in double; the walls' wall-wall density in double, once.",
            true};
  e.info.affinity = true;
  e.info.speed_rank = 1;
  e.info.default_tuning = Tuning{Schedule::affinity, 0};
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) &nlist_avx512_mixed::id,
    return make_table_solver<NlistMixedState>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "nlist_avx512's (a run sorts in update1), then the float pairs written per particle";
  e.sharing[index(Kernel::relocate)] = "nlist_avx512's padded neighbour lists (a run builds them in update1)";
  e.sharing[index(Kernel::update1)] = "plain per-particle loop, nlist_avx512's sort and list build, then the float pairs";
  e.sharing[index(Kernel::collision)] = "two list slots a step on 16 lanes; also sums the fluid's number density for pressure";
  e.sharing[index(Kernel::pressure)] = "walls' lists only (the fluid's density comes from collision's walk), then the equation of state";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop (no intrinsics needed)";
  e.sharing[index(Kernel::pressure_output)] = "the float pairs, then the same code as pressure";
  return {e};
}

}  // namespace mps
