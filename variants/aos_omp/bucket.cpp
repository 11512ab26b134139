// aos_omp bucket build: serial, as in the textbook (the lists are built in particle order).
#include "variants/aos_omp/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_omp {

void bucket(AosState& s) {
  aos::build_buckets(s);
}

}  // namespace mps::aos_omp
