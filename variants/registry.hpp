// The (kernel, variant) registry: every variant folder contributes one entry.
#pragma once

#include <string_view>
#include <vector>

#include "variants/solver.hpp"

namespace mps {

const std::vector<VariantEntry>& variants();
const VariantEntry* find_variant(std::string_view name);

// The available variants of a precision ("" for any), fastest first (VariantInfo::speed_rank).
std::vector<const VariantEntry*> available_by_speed(std::string_view precision = "");

}  // namespace mps
