// soa_avx512: registry entry (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cell_list.hpp"
#include "variants/common/cpu_features.hpp"
#include "variants/soa_avx512/kernels.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<SoaState> kFunctions = kernel_functions<SoaState>({
    {Kernel::bucket, &build_cell_list<SoaState>},
    {Kernel::viscosity, &soa_avx512::viscosity},
    {Kernel::update1, &soa_avx512::update1},
    {Kernel::collision, &soa_avx512::collision},
    {Kernel::pressure, &soa_avx512::pressure},
    {Kernel::pressure_gradient, &soa_avx512::pressure_gradient},
    {Kernel::update2, &soa_avx512::update2},
});

}  // namespace

std::vector<VariantEntry> soa_avx512_entries() {
  VariantEntry e{};
  e.info = {"soa_avx512",
            "SoA",
            "OpenMP",
            "AVX-512F",
            "fp64",
            "Structure of arrays and a counting-sort cell list, neighbour loops on 8 double lanes.",
            true};
  e.info.speed_rank = 4;
  e.make = &table_factory<SoaState, kFunctions, true>;
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "serial counting sort";
  e.sharing[index(Kernel::relocate)] = "none: the SoA layout gathers through the cell list";
  e.sharing[index(Kernel::update1)] = "plain per-particle loop (no intrinsics needed)";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop (no intrinsics needed)";
  describe_defaults(e, kFunctions);
  return {e};
}

}  // namespace mps
