// mps_gather_ceiling: how many doubles one core gathers per second (vgatherdpd, 8 a step) from
// an L2-resident array with neighbour-like indices: the ceiling of the list-based kernels, whose
// every slot gathers 3-4 coordinates. Prints one JSON object (null where AVX-512F cannot run).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "variants/common/cpu_features.hpp"

namespace mps {
double gather_sum_avx512(const double* x, const int* idx, std::size_t n, int passes);
double gather_sum_float_avx512(const float* x, const int* idx, std::size_t n, int passes);
}

int main() {
  const mps::Availability a = mps::avx512f_availability();
  if (!a.available) {
    std::printf("{\"gathered_doubles_per_second\": null, \"gathered_floats_per_second\": null, \"reason\": \"%s\"}\n",
                a.reason.c_str());
    return 0;
  }
  // 41,472 doubles (324 kB, one coordinate array of the dam break) and 2^21 indices, each
  // within 300 of its position as in the bucket-sorted lists.
  const int n = 41472, count = 1 << 21;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = 1e-3 * i;
  std::vector<int> idx(count);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> near(-300, 300);
  for (int i = 0; i < count; ++i) {
    const int centre = static_cast<int>(static_cast<long>(i) * n / count);
    idx[i] = std::min(n - 1, std::max(0, centre + near(rng)));
  }
  const std::vector<float> xf(x.begin(), x.end());
  double best = 0, best_float = 0, sink = 0;
  for (int trial = 0; trial < 5; ++trial) {  // the best of 5: the machine is shared
    auto t0 = std::chrono::steady_clock::now();
    sink += mps::gather_sum_avx512(x.data(), idx.data(), idx.size(), 10);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best = std::max(best, 10.0 * count / s);
    t0 = std::chrono::steady_clock::now();
    sink += mps::gather_sum_float_avx512(xf.data(), idx.data(), idx.size(), 10);
    s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    best_float = std::max(best_float, 10.0 * count / s);
  }
  std::printf("{\"gathered_doubles_per_second\": %.4e, \"gathered_floats_per_second\": %.4e, \"test\": \"vgatherdpd and "
              "vgatherdps zmm, 324 and 162 kB, neighbour-like indices, 1 core, best of 5\", \"checksum\": %.6g}\n",
              best, best_float, sink);
  return 0;
}
