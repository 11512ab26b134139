// soa_avx512_float: registry entries soa_avx512_fp32 and soa_avx512_mixed, the SoA layout with
// 16 float lanes (baseline code; the kernels run only where AVX-512F is available).
#include "variants/common/cpu_features.hpp"
#include "variants/soa_avx512_float/kernels.hpp"

namespace mps {

namespace {

template <FloatMode M>
VariantEntry float_entry(std::string_view name, std::string_view precision, std::string_view description) {
  VariantEntry e{};
  e.info = {name, "SoA", "OpenMP", "AVX-512F", precision, description, true};
  e.make = [](const Params& p, const SolverOptions& o) -> std::unique_ptr<Solver> {
#define MPS_FN(id, ...) static_cast<void (*)(SoaFloatState<M>&)>(&soa_avx512_float::id),
    return make_table_solver<SoaFloatState<M>>(p, o, true, {MPS_KERNELS(MPS_FN)});
#undef MPS_FN
  };
  e.availability = avx512f_availability;
  e.sharing[index(Kernel::bucket)] = "serial counting sort";
  e.sharing[index(Kernel::relocate)] = "none: the SoA layout gathers through the cell list";
  e.sharing[index(Kernel::update1)] = "plain per-particle loop, mirrored into the float copies";
  e.sharing[index(Kernel::update2)] = "plain per-particle loop, mirrored into the float copies";
  e.sharing[index(Kernel::pressure_output)] = "same code as pressure";
  return e;
}

}  // namespace

std::vector<VariantEntry> soa_avx512_float_entries() {
  return {float_entry<FloatMode::fp32>(
              "soa_avx512_fp32", "fp32",
              "soa_avx512 in single precision: the whole state in float (positions, velocities, "
              "pressure, every update), candidate ids 16 at a time from the cell list, float "
              "coordinates gathered, 16-lane AVX-512F pair arithmetic and float sums."),
          float_entry<FloatMode::mixed>(
              "soa_avx512_mixed", "mixed",
              "soa_avx512 in mixed precision: positions, velocities and updates in double; each "
              "candidate's coordinates gathered in double 8 at a time and taken relative to "
              "particle i before rounding to float, velocities and pressures gathered from float "
              "copies, 16-lane float pair arithmetic: accurate anywhere.")};
}

}  // namespace mps
