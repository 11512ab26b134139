// Compares each kernel of a variant with the brute-force all-pairs reference on a cloud.
#pragma once

#include <string>
#include <vector>

#include "kernels/reference.hpp"
#include "variants/solver.hpp"

namespace mps {

struct KernelDifference {
  Kernel kernel;
  int step;             // 0: the kernel alone on fresh buckets; k >= 1: within step k
  std::string field;    // the field with the largest difference
  double max_relative;  // largest |variant - reference| / the field's scale (see .cpp)
  bool types_equal;     // same ghost set afterwards
};

// Each neighbour and update kernel once, from the cloud's state, right after a bucket build.
std::vector<KernelDifference> compare_with_reference(const VariantEntry& variant,
                                                     const reference::Cloud& cloud,
                                                     const SolverOptions& options = {});

// Whole time steps in order (buckets built once per step, as in a run, so the later kernels
// see lists made before the particles moved), compared after every kernel. The cloud must
// move less than the bucket margin per step (throws std::invalid_argument otherwise).
std::vector<KernelDifference> compare_steps_with_reference(const VariantEntry& variant,
                                                           const reference::Cloud& cloud, int steps,
                                                           const SolverOptions& options = {});

}  // namespace mps
