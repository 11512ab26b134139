// Constants: lattice sums against the published values, model coefficients, domain and buckets.
#include <gtest/gtest.h>

#include <cmath>

#include "kernels/params.hpp"
#include "tests/test_helpers.hpp"

namespace mps {
namespace {

TEST(Constants, LatticeSumsMatchPublishedValues) {
  const double l0 = 0.02;
  LatticeConstants c = lattice_constants(l0, 2.1 * l0);
  EXPECT_NEAR(c.n0, 14.418575, 1e-6);
  EXPECT_NEAR(c.lambda / (l0 * l0), 1.701738, 1e-6);
  EXPECT_EQ(c.neighbours, 32);  // 6 at l0, 12 at sqrt2 l0, 8 at sqrt3 l0, 6 at 2 l0
}

TEST(Constants, LatticeSumsAreClosedForm) {
  // Shells of the cubic lattice inside 2.1 l0: (count, |k|^2) = (6,1), (12,2), (8,3), (6,4).
  const double shells[4][2] = {{6, 1}, {12, 2}, {8, 3}, {6, 4}};
  double n0 = 0, lsum = 0;
  for (const auto& s : shells) {
    const double r = std::sqrt(s[1]);
    n0 += s[0] * (2.1 / r - 1.0);
    lsum += s[0] * s[1] * (2.1 / r - 1.0);
  }
  for (double l0 : {1.0, 0.02, 0.005}) {
    LatticeConstants c = lattice_constants(l0, 2.1 * l0);
    EXPECT_NEAR(c.n0, n0, 1e-12) << l0;
    EXPECT_NEAR(c.lambda / (l0 * l0), lsum / n0, 1e-12) << l0;
  }
}

TEST(Constants, InclusiveTestAtTheRadius) {
  // re = 2 l0 exactly: the 6 points at 2 l0 sit on the radius, included with weight 0.
  LatticeConstants c = lattice_constants(1.0, 2.0);
  EXPECT_EQ(c.neighbours, 32);
}

TEST(Constants, ModelCoefficients) {
  Scene s = test::reference_scene("textbook_19136");
  Params p = make_params(s);
  EXPECT_DOUBLE_EQ(p.re, 2.1 * 0.02);
  EXPECT_DOUBLE_EQ(p.rlim, 0.9 * 0.02);
  EXPECT_NEAR(p.A1, 2 * 1e-6 * 3 / (p.n0 * p.lambda), 1e-18);
  EXPECT_NEAR(p.A2, 22.0 * 22.0 / p.n0, 1e-12);
  EXPECT_NEAR(p.A3, -3.0 / p.n0, 1e-15);
  EXPECT_DOUBLE_EQ(p.collision_coefficient, 1.2);
}

TEST(Constants, DomainAndBucketGrid) {
  Scene s = test::reference_scene("textbook_19136");
  Params p = make_params(s);
  const double l0 = 0.02;
  EXPECT_NEAR(p.domain_min[0], -3 * l0, 1e-15);
  EXPECT_NEAR(p.domain_max[0], 1.0 + 3 * l0, 1e-15);
  EXPECT_NEAR(p.domain_max[1], 0.2 + 3 * l0, 1e-15);
  EXPECT_NEAR(p.domain_max[2], 0.6 + 30 * l0, 1e-15);
  EXPECT_NEAR(p.bucket_edge, 2.1 * l0 * 1.1, 1e-15);
  // nB = floor(extent / DB) + 3 per axis
  EXPECT_EQ(p.nbx, static_cast<int>(std::floor(1.12 / (2.31 * l0))) + 3);
  EXPECT_EQ(p.nby, static_cast<int>(std::floor(0.32 / (2.31 * l0))) + 3);
  EXPECT_EQ(p.nbz, static_cast<int>(std::floor(1.26 / (2.31 * l0))) + 3);
  EXPECT_EQ(p.buckets, p.nbx * p.nby * p.nbz);
}

}  // namespace
}  // namespace mps
