// Slab cuts along x (slabs.hpp).
#include "variants/nlist_hwy_mpi/slabs.hpp"

#include <algorithm>
#include <cmath>

namespace mps::slabs {

Cuts::Cuts(int ranks) : cut(ranks + 1, 0.0) {
  cut.front() = -std::numeric_limits<double>::infinity();
  cut.back() = std::numeric_limits<double>::infinity();
}

int Cuts::owner(double x) const {
  // The last r with cut[r] <= x; a NaN position goes to rank 0 (it is a ghost there).
  if (!(x >= cut[1])) return 0;
  const auto it = std::upper_bound(cut.begin() + 1, cut.end() - 1, x);
  return static_cast<int>(it - cut.begin()) - 1;
}

int Profile::bin(double x) const {
  const double b = std::floor((x - x0) / width);
  if (!(b >= 0)) return 0;
  return static_cast<int>(std::min<double>(b, static_cast<double>(cost.size()) - 1));
}

Cuts balanced_cuts(const Profile& p, int ranks, const Cuts& keep) {
  double total = 0;
  for (double c : p.cost) total += c;
  if (!(total > 0) || ranks < 2) return keep;
  Cuts out(ranks);
  double below = 0;  // cost of the bins before b
  std::size_t b = 0;
  for (int r = 1; r < ranks; ++r) {
    const double target = total * r / ranks;
    while (b + 1 < p.cost.size() && below + p.cost[b] < target) below += p.cost[b++];
    const double inside = p.cost[b] > 0 ? std::clamp((target - below) / p.cost[b], 0.0, 1.0) : 0;
    out.cut[r] = p.x0 + (static_cast<double>(b) + inside) * p.width;
    if (out.cut[r] < out.cut[r - 1] && r > 1) out.cut[r] = out.cut[r - 1];
  }
  return out;
}

double imbalance(const Profile& p, const Cuts& c) {
  std::vector<double> share(c.ranks(), 0.0);
  double total = 0;
  for (std::size_t b = 0; b < p.cost.size(); ++b) {
    // A bin split by a cut counts to each side in proportion.
    const double lo = p.x0 + static_cast<double>(b) * p.width, hi = lo + p.width;
    for (int r = 0; r < c.ranks(); ++r) {
      const double a = std::max(lo, c.cut[r]), z = std::min(hi, c.cut[r + 1]);
      if (z > a) share[r] += p.cost[b] * (z - a) / p.width;
    }
    total += p.cost[b];
  }
  if (!(total > 0)) return 1.0;
  return *std::max_element(share.begin(), share.end()) / (total / c.ranks());
}

}  // namespace mps::slabs
