// soa_avx512_float: registry entries soa_avx512_fp32 and soa_avx512_mixed, the SoA layout with
// 16 float lanes (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cell_list.hpp"
#include "variants/common/cpu_features.hpp"
#include "variants/soa_avx512_float/kernels.hpp"

namespace mps {

namespace {

template <FloatMode M>
constexpr KernelFunctions<SoaFloatState<M>> kFunctions = kernel_functions<SoaFloatState<M>>({
    {Kernel::bucket, &build_cell_list<SoaFloatState<M>>},
    {Kernel::viscosity, &soa_avx512_float::viscosity},
    {Kernel::update1, &soa_avx512_float::update1},
    {Kernel::collision, &soa_avx512_float::collision},
    {Kernel::pressure, &soa_avx512_float::pressure},
    {Kernel::pressure_gradient, &soa_avx512_float::pressure_gradient},
    {Kernel::update2, &soa_avx512_float::update2},
});

template <FloatMode M>
VariantEntry float_entry(std::string_view name, std::string_view precision,
                         std::string_view description) {
  VariantEntry e{};
  e.info = {name, "SoA", "OpenMP", "AVX-512F", precision, description, true};
  e.make = &table_factory<SoaFloatState<M>, kFunctions<M>, true>;
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "serial counting sort";
  e.sharing[index(Kernel::relocate)] = "none: the SoA layout gathers through the cell list";
  e.sharing[index(Kernel::update1)] = "plain per-particle loop, mirrored into the float copies";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop, mirrored into the float copies";
  describe_defaults(e, kFunctions<M>);
  return e;
}

}  // namespace

std::vector<VariantEntry> soa_avx512_float_entries() {
  return {float_entry<FloatMode::fp32>("soa_avx512_fp32", "fp32",
                                       "soa_avx512 on 16 float lanes, the whole state in float."),
          float_entry<FloatMode::mixed>(
              "soa_avx512_mixed", "mixed",
              "soa_avx512 on 16 float lanes, positions relative to particle i, state in double.")};
}

}  // namespace mps
