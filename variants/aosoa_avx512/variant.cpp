// aosoa_avx512: registry entries for the paper's proposed method, aosoa_avx512 (blocks of 8
// doubles), and the same code in blocks of 16 floats, aosoa_avx512_fp32 and aosoa_avx512_mixed
// (baseline code; the kernels run only where AVX-512F is available).
#include "variants/aosoa_avx512/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"
#include "variants/common/cpu_features.hpp"

namespace mps {

namespace {

template <class State>
constexpr KernelFunctions<State> kFunctions = kernel_functions<State>({
    {Kernel::bucket, &count_into_buckets<State>},
    {Kernel::relocate, &relocate_into_blocks<State>},
    {Kernel::viscosity, &aosoa_avx512::viscosity},
    {Kernel::update1, &aosoa_avx512::update1},
    {Kernel::collision, &aosoa_avx512::collision},
    {Kernel::pressure, &aosoa_avx512::pressure},
    {Kernel::pressure_gradient, &aosoa_avx512::pressure_gradient},
    {Kernel::update2, &aosoa_avx512::update2},
});

template <class State>
VariantEntry aosoa_entry(std::string_view name, std::string_view precision,
                         std::string_view description, int speed_rank) {
  return table_entry<State, kFunctions<State>>(
      {name, "AoSoA", "OpenMP", "AVX-512F", precision, description, true, false, kDefaultTuning,
       speed_rank},
      avx512f_availability, kAosoaNotes, {});
}

}  // namespace

std::vector<VariantEntry> aosoa_avx512_entries() {
  return {
      aosoa_entry<AosoaState>(
          "aosoa_avx512", "fp64",
          "The paper's method: each bucket relocated into AoSoA blocks of 8, AVX-512F loads.", 3),
      aosoa_entry<AosoaFloatState<FloatMode::fp32>>(
          "aosoa_avx512_fp32", "fp32",
          "aosoa_avx512 in blocks of 16 floats, the whole state in float.", 100),
      aosoa_entry<AosoaFloatState<FloatMode::mixed>>(
          "aosoa_avx512_mixed", "mixed",
          "aosoa_avx512 in blocks of 16 floats relative to each bucket's corner, state in "
          "double.",
          100)};
}

}  // namespace mps
