#include "common/base/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

std::vector<uint64_t> Draw(uint64_t seed, int n) {
  Rng rng(seed);
  std::vector<uint64_t> out(n);
  for (auto& x : out) x = rng();
  return out;
}

TEST(RngTest, SameSeedSameStreamDifferentSeedDifferentStream) {
  EXPECT_EQ(Draw(42, 100), Draw(42, 100));
  EXPECT_NE(Draw(42, 100), Draw(43, 100));
}

TEST(RngTest, ReseedRestartsTheStreamIncludingCachedNormals) {
  Rng rng(7);
  const double first = rng.Normal();
  rng.Normal();
  rng.Seed(7);
  EXPECT_EQ(rng.Normal(), first);
}

TEST(RngTest, UniformIsInUnitIntervalWithMeanAndVarianceOfU01) {
  Rng rng(1);
  const int n = 1'000'000;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / n;
  const double var = sum_sq / n - mean * mean;
  // Standard errors: 0.289/sqrt(n) for the mean, ~0.0745/sqrt(n) for the
  // variance.
  EXPECT_NEAR(mean, 0.5, 5 * 0.289 / std::sqrt(n));
  EXPECT_NEAR(var, 1.0 / 12, 5 * 0.0745 / std::sqrt(n));
}

TEST(RngTest, NormalHasStandardMomentsAndTails) {
  Rng rng(2);
  const int n = 2'000'000;
  double m1 = 0, m2 = 0, m3 = 0, m4 = 0;
  int beyond_2 = 0, beyond_3 = 0;
  for (int i = 0; i < n; ++i) {
    const double z = rng.Normal();
    m1 += z;
    m2 += z * z;
    m3 += z * z * z;
    m4 += z * z * z * z;
    beyond_2 += std::abs(z) > 2;
    beyond_3 += std::abs(z) > 3;
  }
  m1 /= n;
  m2 /= n;
  m3 /= n;
  m4 /= n;
  const double se = 1 / std::sqrt(n);
  EXPECT_NEAR(m1, 0, 5 * se);
  EXPECT_NEAR(m2, 1, 5 * std::sqrt(2.0) * se);
  EXPECT_NEAR(m3, 0, 5 * std::sqrt(15.0) * se);
  EXPECT_NEAR(m4, 3, 5 * std::sqrt(96.0) * se);
  // P(|Z| > 2) = 0.04550, P(|Z| > 3) = 0.002700.
  const double p2 = 0.0455003, p3 = 0.0026998;
  EXPECT_NEAR(beyond_2 / double(n), p2, 5 * std::sqrt(p2 * (1 - p2) / n));
  EXPECT_NEAR(beyond_3 / double(n), p3, 5 * std::sqrt(p3 * (1 - p3) / n));
}

TEST(DeriveSeedTest, DependsOnEveryPathElementAndOrder) {
  EXPECT_EQ(DeriveSeed(1, {2, 3}), DeriveSeed(1, {2, 3}));
  EXPECT_NE(DeriveSeed(1, {2, 3}), DeriveSeed(1, {3, 2}));
  EXPECT_NE(DeriveSeed(1, {2, 3}), DeriveSeed(2, {2, 3}));
  EXPECT_NE(DeriveSeed(1, {2}), DeriveSeed(1, {2, 0}));
}

}  // namespace
}  // namespace remps
