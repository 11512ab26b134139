// Compares each kernel of a variant with the brute-force all-pairs reference on a cloud.
#pragma once

#include <string>
#include <vector>

#include "kernels/reference.hpp"
#include "variants/solver.hpp"

namespace mps {

struct KernelDifference {
  Kernel kernel;
  std::string field;     // the field the kernel writes
  double max_relative;   // largest |variant - reference| / the field's scale (see .cpp)
  bool types_equal;      // same ghost set afterwards
};

// Runs bucket then each neighbour and update kernel once from the cloud's state.
std::vector<KernelDifference> compare_with_reference(const VariantEntry& variant,
                                                     const reference::Cloud& cloud);

}  // namespace mps
