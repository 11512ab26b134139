// The parallel-region timer's listener and clock (kernels/parallel_region.hpp), out of line.
#include "kernels/parallel_region.hpp"

#include <omp.h>

#include <chrono>

namespace mps {

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

ParallelRegionListener*& parallel_region_listener() {
  thread_local ParallelRegionListener* listener = nullptr;
  return listener;
}

double parallel_region_begin() {
  return parallel_region_listener() && !omp_in_parallel() ? now() : -1.0;
}

void parallel_region_end(double start) {
  if (start >= 0 && parallel_region_listener())
    parallel_region_listener()->parallel_region(now() - start);
}

}  // namespace mps
