#include "learner/baselines/gpomdp.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/cmdp/chain.h"
#include "common/model/chain_model.h"
#include "common/policy/chain_policy.h"
#include "common/rollout/rollout.h"

namespace remps {
namespace {

constexpr int kHorizon = 20;

// The exact expected return of a kHorizon-step chain episode from s0.
double ExactReturn(double theta, double omega) {
  const ChainParams params;
  const FiniteCmdp cmdp = ChainFiniteCmdp(params, omega);
  const TabularPolicy pi = ChainPolicyTable(theta);
  const Eigen::MatrixXd k = StateKernel(cmdp, pi);
  const Eigen::VectorXd r = ExpectedReward(cmdp, pi);
  Eigen::VectorXd mu = cmdp.initial;
  double total = 0;
  for (int t = 0; t < kHorizon; ++t) {
    total += mu.dot(r);
    mu = k.transpose() * mu;
  }
  return total;
}

TransitionBatch SampleChain(double theta, double omega, size_t episodes) {
  auto env = *ChainCmdp::Create({.episode_length = kHorizon});
  EXPECT_TRUE(env->Configure(std::vector<double>{omega}).has_value());
  auto worker =
      *RolloutWorker::Create(std::move(env), *ChainPolicy::Create(2, theta));
  TransitionBatch batch(2, 1, episodes * kHorizon);
  EXPECT_TRUE(worker.FillBatch(21, 0, batch).has_value());
  return batch;
}

void ExpectMatchesExactGradient(bool reinforce) {
  const double theta = 0.4, omega = 0.3, h = 1e-5;
  const double d_theta =
      (ExactReturn(theta + h, omega) - ExactReturn(theta - h, omega)) / (2 * h);
  const double d_omega =
      (ExactReturn(theta, omega + h) - ExactReturn(theta, omega - h)) / (2 * h);
  const TransitionBatch batch = SampleChain(theta, omega, 40'000);
  auto policy = *ChainPolicy::Create(2, theta);
  const ChainTransitionModel model{ChainParams{}};
  const auto estimate = EstimateGradient(
      batch, *policy, model, std::vector<double>{omega},
      {.discount = 1.0, .standardise_rewards = false, .reinforce = reinforce});
  ASSERT_TRUE(estimate.has_value()) << estimate.error().message();
  EXPECT_EQ(estimate->episodes, 40'000u);
  EXPECT_NEAR(estimate->mean[0], d_theta, 4 * estimate->standard_error[0]);
  EXPECT_NEAR(estimate->mean[1], d_omega, 4 * estimate->standard_error[1]);
  // The test has power: the standard errors are small against the gradient.
  EXPECT_LT(estimate->standard_error[0], 0.1 * std::abs(d_theta));
}

TEST(GpomdpTest, EstimateAgreesWithTheExactGradientOnTheChain) {
  ExpectMatchesExactGradient(false);
}

TEST(GpomdpTest, ReinforceAgreesWithTheExactGradientOnTheChain) {
  ExpectMatchesExactGradient(true);
}

// Scaling the rewards by their spread, without the mean shift, leaves the
// raw estimate's direction (every component divided by the same factor);
// standardising does not, since it subtracts the batch mean from every step.
TEST(GpomdpTest, ScalingOnlyKeepsTheRawGradientsDirection) {
  const double theta = 0.4, omega = 0.3;
  const TransitionBatch batch = SampleChain(theta, omega, 2000);
  auto policy = *ChainPolicy::Create(2, theta);
  const ChainTransitionModel model{ChainParams{}};
  const auto estimate = [&](bool standardise, bool scale_only) {
    return *EstimateGradient(batch, *policy, model, std::vector<double>{omega},
                             {.discount = 1.0,
                              .standardise_rewards = standardise,
                              .scale_rewards_only = scale_only});
  };
  const auto raw = estimate(false, false), scaled = estimate(true, true),
             standardised = estimate(true, false);
  const double factor = scaled.mean[0] / raw.mean[0];
  EXPECT_GT(factor, 0);
  EXPECT_NEAR(scaled.mean[1] / raw.mean[1], factor, 1e-9 * std::abs(factor));
  // The standardised estimate points elsewhere (its ratios differ).
  EXPECT_GT(std::abs(standardised.mean[1] / standardised.mean[0] -
                     raw.mean[1] / raw.mean[0]),
            1e-3 * std::abs(raw.mean[1] / raw.mean[0]));
}

TEST(GpomdpTest, StepFollowsTheGradientAndStaysInBounds) {
  const TransitionBatch batch = SampleChain(0.95, 0.05, 200);
  auto model = std::make_shared<ChainTransitionModel>(ChainParams{});
  auto env = *ChainCmdp::Create({});
  GpomdpAlgorithm algorithm({.learning_rate = 0.2},
                            *ChainPolicy::Create(2, 0.95), model, env->spec());
  const std::vector<double> theta{0.95}, omega{0.05};
  const auto result =
      algorithm.Step({.samples = &batch, .theta = theta, .omega = omega});
  ASSERT_TRUE(result.has_value()) << result.error().message();
  // Near the global maximum (1, 0) the gradient points there; Adam's first step
  // is the learning rate, clipped at the bounds.
  EXPECT_EQ(result->theta[0], 1.0);
  EXPECT_EQ(result->omega[0], 0.0);
}

TEST(GpomdpTest, MismatchedInputIsAnError) {
  const TransitionBatch batch = SampleChain(0.5, 0.5, 10);
  auto policy = *ChainPolicy::Create(2, 0.5);
  const ChainTransitionModel model{ChainParams{}};
  EXPECT_THAT(EstimateGradient(batch, *policy, model, std::vector<double>{0.5, 0.1}, {}),
              HasError(ErrorCode::kInvalidArgument));
  const TransitionBatch empty(2, 1, 10);
  EXPECT_THAT(EstimateGradient(empty, *policy, model, std::vector<double>{0.5}, {}),
              HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps
