// aos_omp provisional update (textbook UpPcl1), OpenMP over fluid particles, static.
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void update1(AosState& s) {
#pragma omp parallel
  aos::each_shared(s, aos::Over::fluid, aos::Split::even, [&](int i) { aos::update1_of(s, i); });
}

}  // namespace mps::aos_omp
