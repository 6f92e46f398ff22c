#include "common/cmdp/chain.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

TEST(ChainTest, TransitionTableMatchesTheSpec) {
  const ChainParams params;  // k = 0.5
  const double w = 0.3, k = 0.5;
  // Rows: (s, chosen a); columns: P(→ s0), P(→ s1). Spec §1 table.
  const double expected[2][2][2] = {{{w, 1 - w}, {1 - k * w, k * w}},
                                    {{w, 1 - w}, {1 - k * w, k * w}}};
  const double rewards[2][2][2] = {{{2, 0}, {2, 0}}, {{2, 10}, {2, 8}}};
  for (int s = 0; s < 2; ++s) {
    for (int a = 0; a < 2; ++a) {
      for (int next = 0; next < 2; ++next) {
        EXPECT_DOUBLE_EQ(ChainTransitionProbability(params, s, a, next, w),
                         expected[s][a][next]);
        EXPECT_EQ(ChainReward(s, a, next), rewards[s][a][next]);
      }
    }
  }
}

TEST(ChainTest, VariantAppliesKOnlyInS1) {
  const ChainParams variant{.k_only_in_s1 = true};
  EXPECT_DOUBLE_EQ(ChainTransitionProbability(variant, 0, 1, 1, 0.3), 0.3);
  EXPECT_DOUBLE_EQ(ChainTransitionProbability(variant, 1, 1, 1, 0.3), 0.15);
}

TEST(ChainTest, ClosedFormMatchesExactTools) {
  const ChainParams params;
  for (double theta = 0; theta <= 1.0; theta += 0.125) {
    for (double omega = 0; omega <= 1.0; omega += 0.125) {
      const auto j = AverageReward(ChainFiniteCmdp(params, omega),
                                   ChainPolicyTable(theta));
      if (!j) continue;  // θ = 1, ω = 0 and similar are absorbing: not unique
      EXPECT_NEAR(*j, ChainAverageRewardClosedForm(theta, omega, 0.5), 1e-10)
          << theta << " " << omega;
    }
  }
}

TEST(ChainTest, ExtremaAndSymmetryOfJ) {
  EXPECT_DOUBLE_EQ(ChainAverageRewardClosedForm(1, 0, 0.5), 10.0);
  EXPECT_DOUBLE_EQ(ChainAverageRewardClosedForm(0, 1, 0.5), 3.0);
  const ChainParams params;
  for (double theta = 0.05; theta < 1; theta += 0.1) {
    for (double omega = 0.05; omega < 1; omega += 0.1) {
      const double j = *AverageReward(ChainFiniteCmdp(params, omega),
                                      ChainPolicyTable(theta));
      const double mirrored = *AverageReward(ChainFiniteCmdp(params, 1 - theta),
                                             ChainPolicyTable(1 - omega));
      EXPECT_NEAR(j, mirrored, 1e-10) << theta << " " << omega;
    }
  }
}

double SimulatedMeanReward(double theta, double omega, uint64_t seed,
                           double* se) {
  // Long episodes so that the start in s0 does not bias the average.
  auto env = *ChainCmdp::Create({.episode_length = 100'000});
  EXPECT_TRUE(env->Configure(std::vector<double>{omega}).has_value());
  Rng rng(seed);
  std::vector<double> obs(2), action(1);
  double sum = 0, sum_sq = 0;
  const int episodes = 20;
  const int n = episodes * 100'000;
  for (int e = 0; e < episodes; ++e) {
    env->Reset(rng, obs);
    while (env->episode_running()) {
      action[0] = rng.Uniform() < theta ? 0 : 1;
      const double r = env->Step(action, rng, obs).reward;
      sum += r;
      sum_sq += r * r;
    }
  }
  const double mean = sum / n;
  *se = std::sqrt((sum_sq / n - mean * mean) / n);
  return mean;
}

TEST(ChainTest, ClosedFormMatchesLongSimulations) {
  const double points[][2] = {{0.2, 0.8}, {0.7, 0.1}, {0.5, 0.5}, {0.9, 0.6}};
  uint64_t seed = 1;
  for (const auto& p : points) {
    double se = 0;
    const double mean = SimulatedMeanReward(p[0], p[1], seed++, &se);
    // Rewards are 1-dependent here (the next state is a fresh draw), so a
    // margin of 6 naive standard errors is generous but still tight (se ≈
    // 0.003).
    EXPECT_NEAR(mean, ChainAverageRewardClosedForm(p[0], p[1], 0.5), 6 * se)
        << "theta " << p[0] << " omega " << p[1];
  }
}

TEST(ChainTest, EpisodesLastExactlyTheirLength) {
  auto env = *ChainCmdp::Create({.episode_length = 7});
  Rng rng(3);
  std::vector<double> obs(2), action{0.0};
  env->Reset(rng, obs);
  EXPECT_EQ(obs, (std::vector<double>{1, 0}));
  int steps = 0;
  StepKind kind = StepKind::kRunning;
  while (env->episode_running()) {
    kind = env->Step(action, rng, obs).kind;
    ++steps;
  }
  EXPECT_EQ(steps, 7);
  EXPECT_EQ(kind, StepKind::kTimeLimit);
}

TEST(ChainTest, BadInputIsRejected) {
  EXPECT_THAT(ChainCmdp::Create({.slip_ratio_k = 1.5}),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(ChainCmdp::Create({.episode_length = 0}),
              HasError(ErrorCode::kOutOfRange));
  auto env = *ChainCmdp::Create({});
  EXPECT_THAT(env->Configure(std::vector<double>{1.2}),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(env->Configure(std::vector<double>{NAN}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(env->Configure(std::vector<double>{0.1, 0.2}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_EQ(env->configuration()[0], 0.8);  // unchanged by the failed calls
  Rng rng(1);
  std::vector<double> obs(2);
  const auto before_reset = CheckedStep(*env, std::vector<double>{0}, rng, obs);
  ASSERT_FALSE(before_reset.has_value());
  EXPECT_EQ(before_reset.error().code(), ErrorCode::kFailedPrecondition);
  env->Reset(rng, obs);
  EXPECT_THAT(CheckedStep(*env, std::vector<double>{2}, rng, obs),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(CheckedStep(*env, std::vector<double>{0}, rng, std::span<double>(obs).first(1)),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_TRUE(CheckedStep(*env, std::vector<double>{1}, rng, obs).has_value());
}

}  // namespace
}  // namespace remps
