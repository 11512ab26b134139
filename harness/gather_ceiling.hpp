// The gather ceiling's loops at one Highway target (its index in this build's dispatch tables).
#pragma once

#include <cstddef>

namespace mps::gather_ceiling {

// Sums x[idx[i]] for i < n, `passes` times: n / N gathers of N doubles (floats) a pass.
double gather_sum(std::size_t dispatch, const double* x, const int* idx, std::size_t n, int passes);
double gather_sum_float(std::size_t dispatch, const float* x, const int* idx, std::size_t n,
                        int passes);

}  // namespace mps::gather_ceiling
