#include "common/cmdp/cartpole.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

const CartPoleState kState = {0.01, -0.02, 0.03, 0.04};

TEST(CartPoleTest, GoldenDeterministicSteps) {
  // Hand-derived from the classic equations (semi-implicit Euler, τ = 0.02).
  const CartPoleState right = CartPoleDeterministicStep(kState, 10.0);
  const CartPoleState expected_right = {
      0.013493583914951104, 0.17467919574755525, 0.025138625640799835,
      -0.24306871796000815};
  const CartPoleState left = CartPoleDeterministicStep(kState, -10.0);
  const CartPoleState expected_left = {
      0.0056892196579442127, -0.21553901710278936, 0.036839904475520782,
      0.34199522377603919};
  const CartPoleState still = CartPoleDeterministicStep(kState, 0.0);
  const CartPoleState expected_still = {
      0.0095914017864476581, -0.020429910677617076, 0.030989265058160308,
      0.049463252908015523};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(right[i], expected_right[i], 1e-15);
    EXPECT_NEAR(left[i], expected_left[i], 1e-15);
    EXPECT_NEAR(still[i], expected_still[i], 1e-15);
  }
}

TEST(CartPoleTest, StepIsAffineInTheForce) {
  const CartPoleForceResponse response = CartPoleStepResponse(kState);
  const CartPoleState at3 = CartPoleDeterministicStep(kState, 3.0);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(at3[i], response.base[i] + 3.0 * response.sensitivity[i],
                1e-15);
  }
}

TEST(CartPoleTest, NoiselessEnvironmentStepsAndPaysTheFormula) {
  auto env =
      *CartPoleCmdp::Create({.action_noise_std = 0, .state_noise_std = 0});
  ASSERT_TRUE(env->Configure(std::vector<double>{10.0}).has_value());
  ASSERT_TRUE(env->ResetTo(kState).has_value());
  Rng rng(1);
  std::vector<double> obs(4);
  const StepOutcome outcome = env->Step(std::vector<double>{1}, rng, obs);
  EXPECT_NEAR(obs[0], 0.013493583914951104, 1e-15);
  EXPECT_NEAR(obs[3], -0.24306871796000815, 1e-15);
  EXPECT_EQ(outcome.kind, StepKind::kRunning);
  // 10 − F²/20 − 20(1 − cos angle') with F = 10.
  EXPECT_NEAR(outcome.reward, 4.993680827803102, 1e-12);
}

TEST(CartPoleTest, FailureEndsTheEpisodeAndPaysZero) {
  auto env =
      *CartPoleCmdp::Create({.action_noise_std = 0, .state_noise_std = 0});
  ASSERT_TRUE(env->ResetTo({0, 0, 0.25, 0}).has_value());
  Rng rng(1);
  std::vector<double> obs(4);
  const StepOutcome outcome = env->Step(std::vector<double>{0}, rng, obs);
  EXPECT_EQ(outcome.kind, StepKind::kTerminal);
  EXPECT_EQ(outcome.reward, 0.0);
  EXPECT_FALSE(env->episode_running());
  ASSERT_TRUE(env->ResetTo({2.39, 2.0, 0, 0}).has_value());
  EXPECT_EQ(env->Step(std::vector<double>{1}, rng, obs).kind,
            StepKind::kTerminal);
}

TEST(CartPoleTest, TimeLimitStepPaysTheFormula) {
  auto env = *CartPoleCmdp::Create({.max_steps = 3});
  ASSERT_TRUE(env->Configure(std::vector<double>{1.0}).has_value());
  Rng rng(5);
  std::vector<double> obs(4);
  env->Reset(rng, obs);
  std::vector<StepOutcome> outcomes;
  for (int a = 0; env->episode_running(); a = 1 - a) {
    outcomes.push_back(env->Step(std::vector<double>{double(a)}, rng, obs));
  }
  ASSERT_EQ(outcomes.size(), 3u);
  EXPECT_EQ(outcomes.back().kind, StepKind::kTimeLimit);
  EXPECT_GT(outcomes.back().reward, 9.0);  // ≈ 10 − 1/20 for a balanced pole
}

TEST(CartPoleTest, InitialStateIsUniformInTheBox) {
  auto env = *CartPoleCmdp::Create({});
  Rng rng(9);
  std::vector<double> obs(4);
  const int n = 200'000;
  std::vector<double> sum(4, 0), sum_sq(4, 0);
  for (int k = 0; k < n; ++k) {
    env->Reset(rng, obs);
    for (int i = 0; i < 4; ++i) {
      ASSERT_GE(obs[i], -0.05);
      ASSERT_LE(obs[i], 0.05);
      sum[i] += obs[i];
      sum_sq[i] += obs[i] * obs[i];
    }
  }
  const double var = 0.1 * 0.1 / 12;  // U(−0.05, 0.05)
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(sum[i] / n, 0.0, 5 * std::sqrt(var / n));
    EXPECT_NEAR(sum_sq[i] / n, var, 5 * var * std::sqrt(0.8 / n));
  }
}

TEST(CartPoleTest, ForceNoiseHasTheSpecifiedStandardDeviation) {
  // With state noise off, the force is recoverable from the velocity change:
  // F = (ẋ' − base ẋ') / v_ẋ. Its sample std must be 0.1 and its mean ±ω.
  auto env = *CartPoleCmdp::Create({.state_noise_std = 0});
  ASSERT_TRUE(env->Configure(std::vector<double>{8.0}).has_value());
  const CartPoleForceResponse response = CartPoleStepResponse(kState);
  Rng rng(4);
  std::vector<double> obs(4);
  const int n = 100'000;
  double sum = 0, sum_sq = 0;
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(env->ResetTo(kState).has_value());
    env->Step(std::vector<double>{0}, rng, obs);
    const double force = (obs[1] - response.base[1]) / response.sensitivity[1];
    sum += force;
    sum_sq += force * force;
  }
  const double mean = sum / n, std = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, -8.0, 5 * 0.1 / std::sqrt(n));
  EXPECT_NEAR(std, 0.1, 5 * 0.1 / std::sqrt(2.0 * n));
}

TEST(CartPoleTest, StateNoiseHasTheSpecifiedStandardDeviation) {
  auto env = *CartPoleCmdp::Create({.action_noise_std = 0});
  ASSERT_TRUE(env->Configure(std::vector<double>{8.0}).has_value());
  const CartPoleState mean_next = CartPoleDeterministicStep(kState, 8.0);
  Rng rng(6);
  std::vector<double> obs(4);
  const int n = 100'000;
  std::vector<double> sum(4, 0), sum_sq(4, 0);
  for (int k = 0; k < n; ++k) {
    ASSERT_TRUE(env->ResetTo(kState).has_value());
    env->Step(std::vector<double>{1}, rng, obs);
    for (int i = 0; i < 4; ++i) {
      const double e = obs[i] - mean_next[i];
      sum[i] += e;
      sum_sq[i] += e * e;
    }
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(sum[i] / n, 0.0, 5 * 1e-3 / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sum_sq[i] / n), 1e-3, 5 * 1e-3 / std::sqrt(2.0 * n));
  }
}

TEST(CartPoleTest, BadInputIsRejected) {
  EXPECT_THAT(CartPoleCmdp::Create({.action_noise_std = -1}),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(CartPoleCmdp::Create({.state_noise_std = NAN}),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(CartPoleCmdp::Create({.max_steps = 0}),
              HasError(ErrorCode::kOutOfRange));
  auto env = *CartPoleCmdp::Create({});
  const auto too_strong = env->Configure(std::vector<double>{31});
  ASSERT_FALSE(too_strong.has_value());
  EXPECT_NE(too_strong.error().message().find("force_magnitude"),
            std::string::npos);
  EXPECT_THAT(env->Configure(std::vector<double>{-0.1}),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(env->Configure(std::vector<double>{NAN}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(env->ResetTo({0, NAN, 0, 0}),
              HasError(ErrorCode::kInvalidArgument));
  Rng rng(1);
  std::vector<double> obs(4);
  env->Reset(rng, obs);
  EXPECT_THAT(CheckedStep(*env, std::vector<double>{0.5}, rng, obs),
              HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(CheckedStep(*env, std::vector<double>{}, rng, obs),
              HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps
