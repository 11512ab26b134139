// Turns each kernel's cost model into counts for a state: candidate pairs scanned in the 27
// buckets and pairs inside the kernel's radius, per kernel call (outside any timed region).
#pragma once

#include <array>

#include "kernels/kernel_table.hpp"
#include "kernels/params.hpp"
#include "kernels/particles.hpp"

namespace mps {

struct KernelCounts {
  double particles = 0, candidates = 0, pairs = 0;  // per call, every neighbour pass counted
  double flops() const;                             // from the kernel table's cost model
  double bytes() const;                             // the same model's data traffic
  Kernel kernel{};
};

std::array<KernelCounts, kKernelCount> count_work(const ParticleSet& s, const Params& p);

}  // namespace mps
