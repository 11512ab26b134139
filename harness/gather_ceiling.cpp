// mps_gather_ceiling: how many doubles (and floats) one core gathers per second from an
// L2-resident array with neighbour-like indices, with nlist_hwy's own gather at every Highway
// target this CPU runs: the ceiling of the list kernels, whose every slot gathers 3-4
// coordinates, per SIMD width. Prints one JSON object: the best target's figures and each target's.
#include "harness/gather_ceiling.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "variants/common/hwy_targets.hpp"

int main() {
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
  const std::vector<mps::HwyTarget> targets = mps::runnable_hwy_targets();
  std::string per_target;
  double sink = 0, first_doubles = 0, first_floats = 0;
  for (const mps::HwyTarget& t : targets) {
    const std::size_t at = mps::hwy_dispatch_index(t.bit);
    double best = 0, best_float = 0;
    for (int trial = 0; trial < 5; ++trial) {  // the best of 5: the machine is shared
      auto t0 = std::chrono::steady_clock::now();
      sink += mps::gather_ceiling::gather_sum(at, x.data(), idx.data(), idx.size(), 4);
      double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      best = std::max(best, 4.0 * count / s);
      t0 = std::chrono::steady_clock::now();
      sink += mps::gather_ceiling::gather_sum_float(at, xf.data(), idx.data(), idx.size(), 4);
      s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      best_float = std::max(best_float, 4.0 * count / s);
    }
    if (per_target.empty()) first_doubles = best, first_floats = best_float;
    char entry[160];
    std::snprintf(
        entry, sizeof entry,
        "%s\"%s\": {\"gathered_doubles_per_second\": %.4e, \"gathered_floats_per_second\": %.4e}",
        per_target.empty() ? "" : ", ", t.name.c_str(), best, best_float);
    per_target += entry;
  }
  if (targets.empty()) {
    std::printf(
        "{\"gathered_doubles_per_second\": null, \"gathered_floats_per_second\": null, \"reason\": "
        "\"no Highway target runs here\"}\n");
    return 0;
  }
  std::printf(
      "{\"gathered_doubles_per_second\": %.4e, \"gathered_floats_per_second\": %.4e, \"target\": "
      "\"%s\", "
      "\"targets\": {%s}, \"test\": \"nlist_hwy's gather of doubles and a float gather at each "
      "Highway target, "
      "324 and 162 kB, neighbour-like indices, 1 core, best of 5\", \"checksum\": %.6g}\n",
      first_doubles, first_floats, targets.front().name.c_str(), per_target.c_str(), sink);
  return 0;
}
