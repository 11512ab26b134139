// aosoa_avx512_float: registry entries aosoa_avx512_fp32 and aosoa_avx512_mixed, the paper's
// layout with 16 float lanes (baseline code; the kernels run only where AVX-512F is available).
#include "variants/aosoa_avx512_float/kernels.hpp"
#include "variants/common/aosoa_blocks.hpp"
#include "variants/common/cpu_features.hpp"

namespace mps {

namespace {

template <FloatMode M>
VariantEntry float_entry(std::string_view name, std::string_view precision, std::string_view description) {
  VariantEntry e{};
  e.info = {name, "AoSoA", "OpenMP", "AVX-512F", precision, description, true};
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) static_cast<void (*)(AosoaFloatState<M>&)>(&aosoa_avx512_float::id),
    return make_table_solver<AosoaFloatState<M>>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = avx512f_availability;
  describe_aosoa_sharing(e);
  return e;
}

}  // namespace

std::vector<VariantEntry> aosoa_avx512_float_entries() {
  return {float_entry<FloatMode::fp32>(
              "aosoa_avx512_fp32", "fp32",
              "aosoa_avx512 in single precision: the whole state in float (positions, velocities, "
              "pressure, every update), AoSoA blocks of 16 (x16 y16 z16), 16-lane AVX-512F pair "
              "arithmetic and float sums. Its accuracy depends on where the tank sits: float "
              "spacing at 1,000 m is 6e-5 m."),
          float_entry<FloatMode::mixed>(
              "aosoa_avx512_mixed", "mixed",
              "aosoa_avx512 in mixed precision: positions, velocities and updates in double; the "
              "slots hold float positions relative to their bucket's corner and float velocities "
              "and pressures, particle i is taken relative to each neighbour bucket's corner in "
              "double, then every pair is 16-lane float arithmetic: accurate anywhere.")};
}

}  // namespace mps
