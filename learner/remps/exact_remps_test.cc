#include "learner/remps/exact_remps.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/cmdp/chain.h"
#include "common/model/chain_model.h"
#include "common/policy/chain_policy.h"

namespace remps {
namespace {

struct Chain {
  ChainParams params;
  std::unique_ptr<ChainCmdp> env = *ChainCmdp::Create(params);

  ExactRempsAlgorithm Algorithm(double epsilon) const {
    const ChainParams p = params;
    return ExactRempsAlgorithm(
        {.epsilon = epsilon}, *ChainPolicy::Create(2, 0.5),
        std::make_shared<ChainTransitionModel>(params),
        [p](std::span<const double> omega) {
          return ChainFiniteCmdp(p, omega[0]);
        },
        env->spec());
  }
  double J(double theta, double omega) const {
    return ChainAverageRewardClosedForm(theta, omega, params.slip_ratio_k);
  }
};

TEST(ExactRempsTest, KlOfTheReweightedDistributionIsEpsilon) {
  const Chain chain;
  auto algorithm = chain.Algorithm(0.01);
  const std::vector<double> theta{0.4}, omega{0.3};
  const auto result = algorithm.Step({.theta = theta, .omega = omega});
  ASSERT_TRUE(result.has_value()) << result.error().message();
  EXPECT_NEAR(result->kl, 0.01, 1e-8);
  EXPECT_GT(result->primal, chain.J(0.4, 0.3));
}

TEST(ExactRempsTest, TinyEpsilonLeavesTheParametersInPlace) {
  const Chain chain;
  auto algorithm = chain.Algorithm(1e-12);
  for (const auto& start :
       {std::vector<double>{0.2, 0.8}, std::vector<double>{0.6, 0.3}}) {
    const std::vector<double> theta{start[0]}, omega{start[1]};
    const auto result = algorithm.Step({.theta = theta, .omega = omega});
    ASSERT_TRUE(result.has_value()) << result.error().message();
    EXPECT_NEAR(result->theta[0], start[0], 1e-4);
    EXPECT_NEAR(result->omega[0], start[1], 1e-4);
  }
}

TEST(ExactRempsTest, NeverDecreasesJOnTheChainForSmallEpsilon) {
  const Chain chain;
  auto algorithm = chain.Algorithm(1e-3);
  // Starts on and off the symmetry line θ + ω = 1, on both sides of the saddle.
  for (const auto& start :
       {std::vector<double>{0.2, 0.8}, std::vector<double>{0.5, 0.3},
        std::vector<double>{0.1, 0.6}, std::vector<double>{0.7, 0.9}}) {
    std::vector<double> theta{start[0]}, omega{start[1]};
    double j = chain.J(theta[0], omega[0]);
    for (int k = 0; k < 40; ++k) {
      const auto result = algorithm.Step({.theta = theta, .omega = omega});
      ASSERT_TRUE(result.has_value()) << result.error().message();
      theta = result->theta;
      omega = result->omega;
      const double next = chain.J(theta[0], omega[0]);
      EXPECT_GE(next, j - 1e-9)
          << "start " << start[0] << "," << start[1] << " iter " << k;
      j = next;
    }
  }
}

}  // namespace
}  // namespace remps
