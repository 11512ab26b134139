// Applies a run's thread count and tuning to the OpenMP runtime before a kernel runs; the
// neighbour loops say schedule(runtime) and so take the tuning's schedule.
#pragma once

#include <omp.h>

#include "variants/tuning.hpp"

namespace mps {

inline void apply_openmp(int threads, const Tuning& t) {
  omp_set_num_threads(threads);
  switch (t.schedule) {
    case Schedule::static_:
      omp_set_schedule(omp_sched_static, 0);
      break;
    case Schedule::dynamic:
      omp_set_schedule(omp_sched_dynamic, t.chunk);
      break;
    case Schedule::guided:
      omp_set_schedule(omp_sched_guided, 0);
      break;
    // The variant partitions its own loops; any loop left to the runtime keeps its iterations.
    case Schedule::affinity:
      omp_set_schedule(omp_sched_static, 0);
      break;
    case Schedule::none:
      break;
  }
}

}  // namespace mps
