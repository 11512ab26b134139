// The from-1/r pair interactions (kernels/pair_interactions.hpp) against the plain forms they
// rewrite: the same sums within rounding, over random pairs inside the effective radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "kernels/pair_interactions.hpp"

namespace mps {
namespace {

struct Pair {
  double dx, dy, dz, dist2, du, dv, dw, pj;
};

// Pairs from just above the separation floor to just inside re, pressures of either sign
// around a typical hydrostatic value.
std::vector<Pair> random_pairs(double re, int n) {
  std::mt19937_64 rng(20);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(0.02 * re, 0.999 * re);
  std::vector<Pair> pairs;
  while (static_cast<int>(pairs.size()) < n) {
    const double x = unit(rng), y = unit(rng), z = unit(rng);
    const double len = std::sqrt(x * x + y * y + z * z);
    if (len < 1e-3 || len > 1.0) continue;  // a direction drawn uniformly from the ball
    const double r = radius(rng);
    const double dx = r * x / len, dy = r * y / len, dz = r * z / len;
    pairs.push_back({dx, dy, dz, separation2(dx, dy, dz, 0.0), unit(rng), unit(rng), unit(rng),
                     5000.0 + 4000.0 * unit(rng)});
  }
  return pairs;
}

constexpr double kRe = 2.1 * 0.025;  // the dam breaks' effective radius, 2.1 l0

TEST(PairInteractions, WeightFromInverseIsTheWeightWithinRounding) {
  for (const Pair& p : random_pairs(kRe, 1000)) {
    const double w = weight(std::sqrt(p.dist2), kRe);
    EXPECT_NEAR(weight_from_inverse(1.0 / std::sqrt(p.dist2), kRe), w, 8e-16 * (w + 1.0));
  }
}

TEST(PairInteractions, ViscosityFromInverseSumsAsThePlainForm) {
  double plain[3] = {0, 0, 0}, from_inverse[3] = {0, 0, 0}, scale = 0;
  for (const Pair& p : random_pairs(kRe, 1000)) {
    viscosity_pair(p.dist2, kRe, p.du, p.dv, p.dw, plain[0], plain[1], plain[2]);
    viscosity_pair_from_inverse(1.0 / std::sqrt(p.dist2), kRe, p.du, p.dv, p.dw, from_inverse[0],
                                from_inverse[1], from_inverse[2]);
    scale += std::abs(weight(std::sqrt(p.dist2), kRe));
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(from_inverse[c], plain[c], 1e-14 * scale) << c;
}

// One walk's terms a and b give the gradient a - Pmin b, the sum of the plain pair with
// dp = P_j - Pmin.
TEST(PairInteractions, PressureGradientTermsGiveThePlainGradient) {
  const std::vector<Pair> pairs = random_pairs(kRe, 200);
  const auto by_pressure = [](const Pair& a, const Pair& b) { return a.pj < b.pj; };
  const double pmin = std::min_element(pairs.begin(), pairs.end(), by_pressure)->pj;
  double plain[3] = {0, 0, 0}, a[3] = {0, 0, 0}, b[3] = {0, 0, 0}, scale = 0;
  for (const Pair& p : pairs) {
    pressure_gradient_pair(p.dx, p.dy, p.dz, p.dist2, kRe, p.pj - pmin, plain[0], plain[1],
                           plain[2]);
    pressure_gradient_terms_from_inverse(p.dx, p.dy, p.dz, 1.0 / std::sqrt(p.dist2), kRe, p.pj, a,
                                         b);
    // The terms' own size bounds the cancellation in a - Pmin b.
    scale += std::abs(p.pj) * weight(std::sqrt(p.dist2), kRe) / std::sqrt(p.dist2);
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c] - pmin * b[c], plain[c], 1e-13 * scale) << c;
  EXPECT_GT(std::abs(plain[0]) + std::abs(plain[1]) + std::abs(plain[2]), 1e-6 * scale);
}

}  // namespace
}  // namespace mps
