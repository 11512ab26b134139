// Slabs along x: which rank owns a position, which ranks hold it in their halo, and cuts that
// split a measured cost profile evenly (the decomposition of the hybrid MPI variant).
#pragma once

#include <limits>
#include <vector>

namespace mps::slabs {

// cut[r] <= x < cut[r + 1] is rank r's slab; cut[0] = -inf, cut[ranks] = +inf.
struct Cuts {
  std::vector<double> cut;
  explicit Cuts(int ranks = 1);
  int ranks() const { return static_cast<int>(cut.size()) - 1; }
  int owner(double x) const;
  // The ranks whose slab widened by halo on both sides holds x: [first, last], the owner among
  // them (slabs are ordered, so they are contiguous).
  int first_holder(double x, double halo) const { return owner(x - halo); }
  int last_holder(double x, double halo) const { return owner(x + halo); }
};

// A cost profile along x: bin b covers [x0 + b width, x0 + (b + 1) width).
struct Profile {
  double x0 = 0, width = 1;
  std::vector<double> cost;
  int bin(double x) const;  // clamped to the profile
};

// Interior cuts where the cumulative cost reaches r / ranks of the total (linear inside a bin),
// so each rank gets an equal share; a profile of no cost keeps the cuts given.
Cuts balanced_cuts(const Profile& p, int ranks, const Cuts& keep);

// The largest rank share over the mean share, for cuts over the profile (1: perfect balance).
double imbalance(const Profile& p, const Cuts& c);

}  // namespace mps::slabs
