// The two single-precision modes of the float variants: fp32 (the whole state in float) and
// mixed (state and updates in double, pair arithmetic in float on relative coordinates).
#pragma once

#include <type_traits>

namespace mps {

enum class FloatMode { fp32, mixed };

// The precision of per-particle arithmetic (updates, final sums): float in fp32, double in mixed.
template <FloatMode M>
using Real = std::conditional_t<M == FloatMode::fp32, float, double>;

}  // namespace mps
