// soa_avx512: registry entries soa_avx512 (8 double lanes), soa_avx512_fp32 and
// soa_avx512_mixed (16 float lanes), the same kernels on each state (baseline code; the
// kernels run only where AVX-512F is available).
#include "variants/common/cell_list.hpp"
#include "variants/common/cpu_features.hpp"
#include "variants/soa_avx512/kernels.hpp"

namespace mps {

namespace {

template <class State>
constexpr KernelFunctions<State> kFunctions = kernel_functions<State>({
    {Kernel::bucket, &build_cell_list<State>},
    {Kernel::viscosity, &soa_avx512::viscosity},
    {Kernel::update1, &soa_avx512::update1},
    {Kernel::collision, &soa_avx512::collision},
    {Kernel::pressure, &soa_avx512::pressure},
    {Kernel::pressure_gradient, &soa_avx512::pressure_gradient},
    {Kernel::update2, &soa_avx512::update2},
});

template <class State>
VariantEntry soa_entry(std::string_view name, std::string_view precision,
                       std::string_view description, std::string_view updates, int speed_rank) {
  return table_entry<State, kFunctions<State>>(
      {name, "SoA", "OpenMP", "AVX-512F", precision, description, true, false, kDefaultTuning,
       speed_rank},
      avx512f_availability,
      {{Kernel::bucket, "serial counting sort"},
       {Kernel::relocate, "none: the SoA layout gathers through the cell list"},
       {Kernel::update1, updates},
       {Kernel::update2, updates}});
}

}  // namespace

std::vector<VariantEntry> soa_avx512_entries() {
  constexpr std::string_view plain = "plain per-particle loop (no intrinsics needed)",
                             mirrored = "plain per-particle loop, mirrored into the float copies";
  return {
      soa_entry<SoaState>(
          "soa_avx512", "fp64",
          "Structure of arrays and a counting-sort cell list, neighbour loops on 8 double lanes.",
          plain, 4),
      soa_entry<SoaFloatState<FloatMode::fp32>>(
          "soa_avx512_fp32", "fp32", "soa_avx512 on 16 float lanes, the whole state in float.",
          mirrored, 100),
      soa_entry<SoaFloatState<FloatMode::mixed>>(
          "soa_avx512_mixed", "mixed",
          "soa_avx512 on 16 float lanes, positions relative to particle i, state in double.",
          mirrored, 100)};
}

}  // namespace mps
