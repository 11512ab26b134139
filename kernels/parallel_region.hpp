// Times a kernel's OpenMP parallel regions, so a run can record each kernel's serial part (its
// time outside them): the thread model's measured serial sections (docs/model.md).
#pragma once

namespace mps {

// What listens to regions: the harness's kernel timer, for the call it is timing.
class ParallelRegionListener {
 public:
  virtual void parallel_region(double seconds) = 0;  // one region ended after this long

 protected:
  ~ParallelRegionListener() = default;
};

// The calling thread's listener, null outside a timed call. Out of line with the clock
// (kernels/parallel_region.cpp, baseline code), so an AVX-512 object holds no weak copy.
ParallelRegionListener*& parallel_region_listener();
// The region's start for its listener (negative: none, or already inside a parallel region,
// whose time is the outer region's), and its end.
double parallel_region_begin();
void parallel_region_end(double start);

namespace {  // internal linkage in every object: no weak code shared across instruction sets

// Put in the block holding one `#pragma omp parallel` region: reports the region's wall time.
class ParallelRegionTimer {
 public:
  ParallelRegionTimer() : start_(parallel_region_begin()) {}
  ~ParallelRegionTimer() { parallel_region_end(start_); }
  ParallelRegionTimer(const ParallelRegionTimer&) = delete;
  ParallelRegionTimer& operator=(const ParallelRegionTimer&) = delete;

 private:
  double start_;
};

}  // namespace

}  // namespace mps
