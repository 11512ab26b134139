// aosoa_avx512_float: registry entries aosoa_avx512_fp32 and aosoa_avx512_mixed, the paper's
// layout with 16 float lanes (baseline code; the kernels run only where AVX-512F is available).
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"
#include "variants/common/cpu_features.hpp"

namespace mps {

namespace {

template <FloatMode M>
constexpr KernelFunctions<AosoaFloatState<M>> kFunctions = kernel_functions<AosoaFloatState<M>>({
    {Kernel::bucket, &count_into_buckets<AosoaFloatState<M>>},
    {Kernel::relocate, &relocate_into_blocks<AosoaFloatState<M>>},
    {Kernel::viscosity, &aosoa_avx512_float::viscosity},
    {Kernel::update1, &aosoa_avx512_float::update1},
    {Kernel::collision, &aosoa_avx512_float::collision},
    {Kernel::pressure, &aosoa_avx512_float::pressure},
    {Kernel::pressure_gradient, &aosoa_avx512_float::pressure_gradient},
    {Kernel::update2, &aosoa_avx512_float::update2},
});

template <FloatMode M>
VariantEntry float_entry(std::string_view name, std::string_view precision,
                         std::string_view description) {
  VariantEntry e{};
  e.info = {name, "AoSoA", "OpenMP", "AVX-512F", precision, description, true};
  e.make = &table_factory<AosoaFloatState<M>, kFunctions<M>, true>;
  e.availability = avx512f_availability;
  describe_aosoa_sharing(e);
  describe_defaults(e, kFunctions<M>);
  return e;
}

}  // namespace

std::vector<VariantEntry> aosoa_avx512_float_entries() {
  return {float_entry<FloatMode::fp32>(
              "aosoa_avx512_fp32", "fp32",
              "aosoa_avx512 in blocks of 16 floats, the whole state in float."),
          float_entry<FloatMode::mixed>(
              "aosoa_avx512_mixed", "mixed",
              "aosoa_avx512 in blocks of 16 floats relative to each bucket's corner, state in "
              "double.")};
}

}  // namespace mps
