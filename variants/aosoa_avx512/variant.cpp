// aosoa_avx512: registry entry for the paper's proposed method (baseline code; the kernels
// run only where AVX-512F is available).
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"
#include "variants/common/cpu_features.hpp"

namespace mps {

namespace {

constexpr KernelFunctions<AosoaState> kFunctions = kernel_functions<AosoaState>({
    {Kernel::bucket, &count_into_buckets<AosoaState>},
    {Kernel::relocate, &relocate_into_blocks<AosoaState>},
    {Kernel::viscosity, &aosoa_avx512::viscosity},
    {Kernel::update1, &aosoa_avx512::update1},
    {Kernel::collision, &aosoa_avx512::collision},
    {Kernel::pressure, &aosoa_avx512::pressure},
    {Kernel::pressure_gradient, &aosoa_avx512::pressure_gradient},
    {Kernel::update2, &aosoa_avx512::update2},
});

}  // namespace

std::vector<VariantEntry> aosoa_avx512_entries() {
  VariantEntry e{};
  e.info = {"aosoa_avx512",
            "AoSoA",
            "OpenMP",
            "AVX-512F",
            "fp64",
            "The paper's method: each bucket relocated into AoSoA blocks of 8, AVX-512F loads.",
            true};
  e.info.speed_rank = 3;
  e.make = &table_factory<AosoaState, kFunctions, true>;
  e.availability = avx512f_availability;
  describe_aosoa_sharing(e);
  describe_defaults(e, kFunctions);
  return {e};
}

}  // namespace mps
