#include "learner/remps/dual.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "common/base/random.h"
#include "common/base/status_matchers.h"

namespace remps {
namespace {

std::vector<double> RandomRewards(int n, uint64_t seed, double scale = 1.0) {
  Rng rng(seed);
  std::vector<double> r(n);
  for (double& x : r) x = scale * (rng.Normal() + 0.3 * rng.Uniform());
  return r;
}

TEST(DualTest, KlEqualsEpsilonAtTheOptimumOfAnExactFiniteProblem) {
  // A finite distribution with non-uniform probabilities, as exact REMPS sees
  // d^{P,π}.
  Rng rng(1);
  const int n = 50;
  std::vector<double> p(n), r = RandomRewards(n, 2);
  for (double& x : p) x = 0.1 + rng.Uniform();
  const double total = std::accumulate(p.begin(), p.end(), 0.0);
  for (double& x : p) x /= total;
  for (double eps : {1e-4, 1e-2, 0.3}) {
    const auto s = SolveDual(r, p, {.epsilon = eps});
    ASSERT_TRUE(s.has_value()) << s.error().message();
    EXPECT_NEAR(s->kl, eps, 1e-6 * std::max(1.0, eps)) << s->description;
    EXPECT_NEAR(std::accumulate(s->weights.begin(), s->weights.end(), 0.0), 1.0,
                1e-12);
    EXPECT_GT(s->primal, s->baseline_mean);
  }
}

TEST(DualTest, KlEqualsEpsilonOnSamplesAndPrimalGrowsWithEpsilon) {
  const std::vector<double> r = RandomRewards(10'000, 3);
  double previous_primal = -1e300;
  for (double eps : {1e-6, 1e-3, 0.1, 1.0}) {
    const auto s = SolveDual(r, {}, {.epsilon = eps});
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->kl, eps, 1e-6 * std::max(1.0, eps));
    EXPECT_GT(s->primal, previous_primal);
    EXPECT_LE(s->effective_sample_size, 10'000.0);
    previous_primal = s->primal;
  }
}

TEST(DualTest, TinyEpsilonGivesUniformWeights) {
  const std::vector<double> r = RandomRewards(1000, 4);
  const auto s = SolveDual(r, {}, {.epsilon = 1e-12});
  ASSERT_TRUE(s.has_value());
  for (double w : s->weights) EXPECT_NEAR(w, 1e-3, 1e-8);
  EXPECT_NEAR(s->effective_sample_size, 1000, 1e-2);
  EXPECT_NEAR(s->primal, s->baseline_mean, 1e-5);
}

TEST(DualTest, ResultDoesNotDependOnTheRewardScale) {
  const std::vector<double> r = RandomRewards(500, 5);
  std::vector<double> wide(r.size());
  for (size_t i = 0; i < r.size(); ++i)
    wide[i] = 1e6 * r[i] + 3e6;  // spans ~1e6
  const auto a = SolveDual(r, {}, {.epsilon = 0.05});
  const auto b = SolveDual(wide, {}, {.epsilon = 0.05});
  ASSERT_TRUE(a.has_value() && b.has_value());
  EXPECT_NEAR(b->kl, 0.05, 1e-7);
  EXPECT_NEAR(b->eta, 1e6 * a->eta, 1e-5 * b->eta);
  for (size_t i = 0; i < r.size(); ++i)
    EXPECT_NEAR(a->weights[i], b->weights[i], 1e-9);
}

TEST(DualTest, ConstantRewardsAndASingleSampleLeaveTheWeightsAlone) {
  for (const std::vector<double>& r :
       {std::vector<double>(7, 2.5), std::vector<double>{42.0}}) {
    const auto s = SolveDual(r, {}, {.epsilon = 0.1});
    ASSERT_TRUE(s.has_value());
    EXPECT_EQ(s->eta, INFINITY);
    EXPECT_EQ(s->kl, 0.0);
    for (double w : s->weights) EXPECT_DOUBLE_EQ(w, 1.0 / r.size());
    EXPECT_DOUBLE_EQ(s->primal, r[0]);
  }
}

TEST(DualTest, HugeEpsilonPutsAllWeightOnTheBestSamples) {
  const std::vector<double> r = {1, 3, 2, 3, 0};
  const auto s = SolveDual(r, {}, {.epsilon = 100});
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->eta, 0.0);
  EXPECT_DOUBLE_EQ(s->weights[1], 0.5);
  EXPECT_DOUBLE_EQ(s->weights[3], 0.5);
  EXPECT_DOUBLE_EQ(s->primal, 3.0);
  EXPECT_NEAR(s->kl, std::log(2.5), 1e-12);  // log(N / #best)
}

TEST(DualTest, WarmStartReachesTheSameOptimum) {
  const std::vector<double> r = RandomRewards(2000, 6);
  const auto cold = SolveDual(r, {}, {.epsilon = 0.01});
  ASSERT_TRUE(cold.has_value());
  const auto warm =
      SolveDual(r, {}, {.epsilon = 0.01, .initial_x = 3 * cold->x});
  ASSERT_TRUE(warm.has_value());
  EXPECT_NEAR(warm->eta, cold->eta, 1e-6 * cold->eta);
}

TEST(DualTest, RegularisationMovesEtaTowardOne) {
  // λ(η² + η⁻²) is smallest at η = 1; with rewards whose free optimum has η ≪ 1
  // the regularised η is larger and the KL smaller than ε.
  std::vector<double> r = RandomRewards(1000, 7, 1e-3);
  const auto free = SolveDual(r, {}, {.epsilon = 0.01});
  const auto regular =
      SolveDual(r, {}, {.epsilon = 0.01, .regularisation = 1e-4});
  ASSERT_TRUE(free.has_value() && regular.has_value());
  EXPECT_GT(regular->eta, free->eta);
  EXPECT_LT(regular->kl, 0.01);
}

TEST(DualTest, BadInputIsAnError) {
  const std::vector<double> r = {1, 2, 3};
  EXPECT_THAT(SolveDual({}, {}, {}), HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(SolveDual(r, {}, {.epsilon = 0}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(SolveDual(r, {}, {.epsilon = NAN}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(SolveDual(std::vector<double>{1, NAN}, {}, {}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(SolveDual(std::vector<double>{1, INFINITY}, {}, {}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(SolveDual(r, std::vector<double>{0.5, 0.5}, {}),
              HasError(ErrorCode::kInvalidArgument));
  const auto not_normalised =
      SolveDual(r, std::vector<double>{0.5, 0.5, 0.5}, {});
  ASSERT_FALSE(not_normalised.has_value());
  EXPECT_NE(not_normalised.error().message().find("sum to"), std::string::npos);
}

}  // namespace
}  // namespace remps
