// aos_omp correction (textbook UpPcl2), OpenMP over fluid particles, static.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void update2(AosState& s) {
#pragma omp parallel
  aos::each_shared(s, aos::Over::fluid, aos::Split::even, [&](int i) { aos::update2_of(s, i); });
}

}  // namespace mps::aos_omp
