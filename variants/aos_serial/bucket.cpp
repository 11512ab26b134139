// aos_serial bucket build (textbook MkBkt): linked lists in particle order.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void bucket(AosState& s) {
  aos::build_buckets(s);
}

}  // namespace mps::aos_serial
