// The hybrid variant's slab decomposition: owners, halo holders and balanced cuts against
// values worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "variants/nlist_hwy_mpi/slabs.hpp"

namespace mps::slabs {
namespace {

Cuts cuts_at(std::initializer_list<double> interior) {
  Cuts c(static_cast<int>(interior.size()) + 1);
  int r = 1;
  for (double x : interior) c.cut[r++] = x;
  return c;
}

TEST(Slabs, OwnerIsTheSlabHoldingTheLeftEdgeAndNotTheRight) {
  const Cuts c = cuts_at({1.0, 2.0});
  EXPECT_EQ(c.owner(-5.0), 0);
  EXPECT_EQ(c.owner(0.999), 0);
  EXPECT_EQ(c.owner(1.0), 1);
  EXPECT_EQ(c.owner(1.999), 1);
  EXPECT_EQ(c.owner(2.0), 2);
  EXPECT_EQ(c.owner(1e9), 2);
  EXPECT_EQ(c.owner(std::nan("")), 0);
}

TEST(Slabs, HaloHoldersAreEveryRankWithinTheHaloAcrossNarrowSlabs) {
  const Cuts c = cuts_at({1.0, 1.1, 1.2, 3.0});  // slabs 1 and 2 narrower than the halo
  EXPECT_EQ(c.first_holder(1.05, 0.3), 0);
  EXPECT_EQ(c.last_holder(1.05, 0.3), 3);
  EXPECT_EQ(c.first_holder(2.5, 0.3), 3);
  EXPECT_EQ(c.last_holder(2.5, 0.3), 3);
  EXPECT_EQ(c.last_holder(2.8, 0.3), 4);
}

TEST(Slabs, BalancedCutsSplitTheCostEvenly) {
  // Bins of width 1 from 0: costs 4, 0, 0, 4: two ranks cut at the end of the first bin's
  // share (x = 1: the zero bins are where the cumulative cost reaches 4), four at 0.5, 1, 3.5.
  Profile p{0.0, 1.0, {4, 0, 0, 4}};
  const Cuts two = balanced_cuts(p, 2, Cuts(2));
  EXPECT_DOUBLE_EQ(two.cut[1], 1.0);
  EXPECT_DOUBLE_EQ(imbalance(p, two), 1.0);
  const Cuts four = balanced_cuts(p, 4, Cuts(4));
  EXPECT_DOUBLE_EQ(four.cut[1], 0.5);
  EXPECT_DOUBLE_EQ(four.cut[2], 1.0);
  EXPECT_DOUBLE_EQ(four.cut[3], 3.5);
  EXPECT_NEAR(imbalance(p, four), 1.0, 1e-12);
  // Uneven cuts: ranks get 6 and 2 of 8, so the largest share is 1.5 times the mean.
  EXPECT_DOUBLE_EQ(imbalance(p, cuts_at({3.5})), 1.5);
}

TEST(Slabs, NoCostKeepsTheCuts) {
  Profile p{0.0, 1.0, {0, 0, 0}};
  const Cuts keep = cuts_at({0.7});
  EXPECT_DOUBLE_EQ(balanced_cuts(p, 2, keep).cut[1], 0.7);
}

}  // namespace
}  // namespace mps::slabs
