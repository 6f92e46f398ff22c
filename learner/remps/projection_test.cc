#include "learner/remps/projection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/base/status_matchers.h"
#include "common/cmdp/cartpole.h"
#include "common/cmdp/chain.h"
#include "common/model/cartpole_model.h"
#include "common/model/chain_model.h"
#include "common/policy/chain_policy.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/rollout/rollout.h"

namespace remps {
namespace {

const std::vector<double> kCartPoleTheta = {0.2,  -0.5, 1.0,  0.3,  0.1,
                                            -0.2, 0.5,  -1.0, -0.3, -0.1};

struct CartPoleFixture {
  std::unique_ptr<CartPoleCmdp> env = *CartPoleCmdp::Create({});
  CartPoleTransitionModel model = *CartPoleTransitionModel::Create({});
  TransitionBatch batch{4, 1, 40'000};
  std::unique_ptr<LinearSoftmaxPolicy> start_policy =
      *LinearSoftmaxPolicy::Create(4, 2);
  std::vector<double> uniform;

  CartPoleFixture() {
    EXPECT_TRUE(env->Configure(std::vector<double>{8.0}).has_value());
    auto policy = *LinearSoftmaxPolicy::Create(4, 2);
    EXPECT_TRUE(policy->SetParams(kCartPoleTheta).has_value());
    auto worker = *RolloutWorker::Create(env->Clone(), std::move(policy));
    EXPECT_TRUE(worker.FillBatch(5, 0, batch).has_value());
    uniform.assign(batch.size(), 1.0);
  }
};

// θ itself is not identified (adding one vector to every action's weights
// leaves the policy unchanged, and |x| stays small, so its weight is poorly
// determined), so compare the policies: the mean |π̂(a0|s) − π(a0|s)| over the
// sample states.
double MeanPolicyGap(const TransitionBatch& batch,
                     std::span<const double> theta) {
  auto truth = *LinearSoftmaxPolicy::Create(4, 2);
  auto fitted = *LinearSoftmaxPolicy::Create(4, 2);
  EXPECT_TRUE(truth->SetParams(kCartPoleTheta).has_value());
  EXPECT_TRUE(fitted->SetParams(theta).has_value());
  double gap = 0;
  std::vector<double> s(4), a{0.0};
  for (size_t i = 0; i < batch.size(); ++i) {
    for (int k = 0; k < 4; ++k) s[k] = batch.state(i)[k];
    gap += std::abs(std::exp(truth->LogProb(s, a)) -
                    std::exp(fitted->LogProb(s, a)));
  }
  return gap / batch.size();
}

void ExpectRecoversCartPole(const CartPoleFixture& f,
                            const ProjectionResult& r) {
  EXPECT_NEAR(r.omega[0], 8.0, 0.02) << r.description;
  EXPECT_LT(MeanPolicyGap(f.batch, r.theta), 0.01) << r.description;
  EXPECT_GE(r.final_objective, r.initial_objective);
}

TEST(ProjectionTest, StateKernelRecoversTheSamplingParametersOnCartPole) {
  CartPoleFixture f;
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  const ProjectionInput input{.samples = &samples,
                              .policy = f.start_policy.get(),
                              .model = &f.model,
                              .omega = {12.0},
                              .spec = &f.env->spec(),
                              .num_threads = 2};
  const auto result = ProjectStateKernel(input);
  ASSERT_TRUE(result.has_value()) << result.error().message();
  ExpectRecoversCartPole(f, *result);
}

TEST(ProjectionTest, DisjointRecoversTheSamplingParametersOnCartPole) {
  CartPoleFixture f;
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  const ProjectionInput input{.samples = &samples,
                              .policy = f.start_policy.get(),
                              .model = &f.model,
                              .omega = {4.0},
                              .spec = &f.env->spec()};
  const auto result = ProjectDisjoint(input);
  ASSERT_TRUE(result.has_value()) << result.error().message();
  ExpectRecoversCartPole(f, *result);
}

TEST(ProjectionTest, ThreadCountDoesNotChangeTheResultBeyondRoundOff) {
  CartPoleFixture f;
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  ProjectionInput input{.samples = &samples,
                        .policy = f.start_policy.get(),
                        .model = &f.model,
                        .omega = {10.0},
                        .spec = &f.env->spec()};
  const auto one = ProjectStateKernel(input);
  input.num_threads = 2;
  const auto two = ProjectStateKernel(input);
  ASSERT_TRUE(one.has_value() && two.has_value());
  EXPECT_NEAR(one->omega[0], two->omega[0], 1e-6);
}

struct ChainFixture {
  ChainParams params;
  std::unique_ptr<ChainCmdp> env = *ChainCmdp::Create(params);
  ChainTransitionModel model{params};
  TransitionBatch batch{2, 1, 100'000};
  std::unique_ptr<ChainPolicy> start_policy = *ChainPolicy::Create(2, 0.5);
  std::vector<double> uniform;

  ChainFixture(double theta, double omega) {
    EXPECT_TRUE(env->Configure(std::vector<double>{omega}).has_value());
    auto worker =
        *RolloutWorker::Create(env->Clone(), *ChainPolicy::Create(2, theta));
    EXPECT_TRUE(worker.FillBatch(9, 0, batch).has_value());
    uniform.assign(batch.size(), 1.0);
  }
};

TEST(ProjectionTest, StationaryRecoversTheSamplingParametersOnTheChain) {
  ChainFixture f(0.3, 0.6);
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  const ProjectionInput input{.samples = &samples,
                              .policy = f.start_policy.get(),
                              .model = &f.model,
                              .omega = {0.5},
                              .spec = &f.env->spec()};
  const auto result = ProjectStationary(input);
  ASSERT_TRUE(result.has_value()) << result.error().message();
  // Standard errors with 1e5 samples are about 0.002.
  EXPECT_NEAR(result->theta[0], 0.3, 0.01);
  EXPECT_NEAR(result->omega[0], 0.6, 0.01);
}

TEST(ProjectionTest, DisjointRecoversTheSamplingParametersOnTheChain) {
  ChainFixture f(0.7, 0.2);
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  const ProjectionInput input{.samples = &samples,
                              .policy = f.start_policy.get(),
                              .model = &f.model,
                              .omega = {0.5},
                              .spec = &f.env->spec()};
  const auto result = ProjectDisjoint(input);
  ASSERT_TRUE(result.has_value()) << result.error().message();
  EXPECT_NEAR(result->theta[0], 0.7, 0.01);
  EXPECT_NEAR(result->omega[0], 0.2, 0.01);
}

TEST(ProjectionTest, BiasCorrectionCancelsAMisSpecifiedModelsOffset) {
  // Samples drawn under slip factor k = 0.5, ω = 0.2; the model believes
  // k = 0.8, so its maximum-likelihood ω is off (the sampling error is about
  // 0.002).
  ChainFixture f(0.7, 0.2);
  const ChainTransitionModel biased({.slip_ratio_k = 0.8});
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  ProjectionInput input{.samples = &samples,
                        .policy = f.start_policy.get(),
                        .model = &biased,
                        .omega = {0.2},
                        .spec = &f.env->spec()};
  const auto plain = ProjectDisjoint(input);
  ASSERT_TRUE(plain.has_value()) << plain.error().message();
  EXPECT_GT(std::abs(plain->omega[0] - 0.2), 0.01);
  // Unweighted samples carry no preference: the corrected ω stays where the
  // samples were drawn.
  input.configuration_bias_correction = true;
  const auto corrected = ProjectDisjoint(input);
  ASSERT_TRUE(corrected.has_value()) << corrected.error().message();
  EXPECT_NEAR(corrected->omega[0], 0.2, 1e-9);
  EXPECT_EQ(corrected->theta, plain->theta);  // the policy half is the same

  // Weights that favour the transitions of state 0 move ω by the weighted
  // estimate's distance from the unweighted one.
  std::vector<double> tilted(f.batch.size());
  for (size_t i = 0; i < tilted.size(); ++i)
    tilted[i] = f.batch.state(i)[0] > 0.5 ? 2.0 : 1.0;
  const auto weighted = *WeightedSamples::Create(f.batch, tilted);
  input.samples = &weighted;
  input.configuration_bias_correction = false;
  const auto weighted_plain = ProjectDisjoint(input);
  input.configuration_bias_correction = true;
  const auto weighted_corrected = ProjectDisjoint(input);
  ASSERT_TRUE(weighted_plain.has_value() && weighted_corrected.has_value());
  EXPECT_NEAR(weighted_corrected->omega[0],
              0.2 + weighted_plain->omega[0] - plain->omega[0], 1e-6);
}

TEST(ProjectionTest, StateKernelOnTheChainIsNotIdentifiable) {
  ChainFixture f(0.2, 0.8);
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  const ProjectionInput input{.samples = &samples,
                              .policy = f.start_policy.get(),
                              .model = &f.model,
                              .omega = {0.8},
                              .spec = &f.env->spec()};
  const auto result = ProjectStateKernel(input);
  ASSERT_FALSE(result.has_value());
  EXPECT_EQ(result.error().code(), ErrorCode::kNotIdentifiable);
  EXPECT_NE(result.error().message().find("stationary or the disjoint"),
            std::string::npos);
}

TEST(ProjectionTest, PolicyOnlyLeavesOmegaAlone) {
  ChainFixture f(0.7, 0.2);
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  const ProjectionInput input{.samples = &samples,
                              .policy = f.start_policy.get(),
                              .model = &f.model,
                              .omega = {0.5},
                              .spec = &f.env->spec()};
  const auto result = ProjectPolicyOnly(input);
  ASSERT_TRUE(result.has_value());
  EXPECT_EQ(result->omega[0], 0.5);
  EXPECT_NEAR(result->theta[0], 0.7, 0.01);
}

TEST(ProjectionTest, StationaryLossGradientMatchesFiniteDifferences) {
  ChainFixture f(0.3, 0.6);
  Rng rng(2);
  std::vector<double> weights(f.batch.size());
  for (double& w : weights) w = rng.Uniform();
  const auto samples = *WeightedSamples::Create(f.batch, weights);
  const ProjectionInput input{.samples = &samples,
                              .policy = f.start_policy.get(),
                              .model = &f.model,
                              .omega = {0.5},
                              .spec = &f.env->spec()};
  for (const auto& z :
       {std::vector<double>{0.3, 0.6}, std::vector<double>{0.023, 0.999},
        std::vector<double>{0.9, 0.05}}) {
    std::vector<double> grad(2);
    ASSERT_TRUE(StationaryLoss(input, z, grad).has_value());
    for (int j = 0; j < 2; ++j) {
      const double h = 1e-7;
      auto plus = z, minus = z;
      plus[j] += h;
      minus[j] -= h;
      const double fd = (*StationaryLoss(input, plus, {}) -
                         *StationaryLoss(input, minus, {})) /
                        (2 * h);
      EXPECT_NEAR(grad[j], fd, 1e-5 * std::max(1.0, std::abs(fd)))
          << "z = " << z[0] << ", " << z[1] << " coordinate " << j;
    }
  }
}

TEST(ProjectionTest, BadInputIsAnError) {
  ChainFixture f(0.5, 0.5);
  std::vector<double> bad = f.uniform;
  bad[3] = NAN;
  EXPECT_THAT(WeightedSamples::Create(f.batch, bad),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(WeightedSamples::Create(f.batch, std::vector<double>(3, 1.0)),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(WeightedSamples::Create(f.batch,
                                      std::vector<double>(f.batch.size(), 0.0)),
              HasError(ErrorCode::kInvalidArgument));
  const auto samples = *WeightedSamples::Create(f.batch, f.uniform);
  ProjectionInput input{.samples = &samples,
                        .policy = f.start_policy.get(),
                        .model = &f.model,
                        .omega = {1.5},
                        .spec = &f.env->spec()};
  EXPECT_FALSE(ProjectDisjoint(input).has_value());  // ω outside [0, 1]
  input.omega = {0.5};
  input.num_threads = 0;
  EXPECT_THAT(ProjectDisjoint(input), HasError(ErrorCode::kInvalidArgument));
  CartPoleFixture c;
  input.spec = &c.env->spec();
  EXPECT_FALSE(
      ProjectStationary(input).has_value());  // cart-pole states are not finite
}

}  // namespace
}  // namespace remps
