// aos_serial pressure (textbook MkPrs), a plain loop over non-ghost particles.
#include "variants/aos_serial/kernels.hpp"
#include "variants/common/aos_kernels.hpp"

namespace mps::aos_serial {

void pressure(AosState& s) {
  const auto wet = aos::wet_buckets(s);
  aos::each(s, aos::Over::non_ghost, [&](int i) { aos::pressure_unless_dry(s, wet, i); });
}

}  // namespace mps::aos_serial
