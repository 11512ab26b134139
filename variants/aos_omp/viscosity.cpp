// aos_omp viscosity (textbook VscTrm), OpenMP over fluid particles, tuned schedule.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void viscosity(AosState& s) {
#pragma omp parallel
  aos::each_shared(s, aos::Over::fluid, aos::Split::tuned, [&](int i) { aos::viscosity_of(s, i); });
}

}  // namespace mps::aos_omp
