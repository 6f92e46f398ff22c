#include "learner/remps/remps_algorithm.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/base/status_matchers.h"
#include "common/cmdp/chain.h"
#include "common/model/chain_model.h"
#include "common/policy/chain_policy.h"
#include "common/rollout/rollout.h"

namespace remps {
namespace {

TransitionBatch ChainBatch(size_t n) {
  auto env = *ChainCmdp::Create({});
  EXPECT_TRUE(env->Configure(std::vector<double>{0.8}).has_value());
  auto worker =
      *RolloutWorker::Create(std::move(env), *ChainPolicy::Create(2, 0.2));
  TransitionBatch batch(2, 1, n);
  EXPECT_TRUE(worker.FillBatch(3, 0, batch).has_value());
  return batch;
}

RempsAlgorithm Make(Projection projection, double epsilon = 0.01) {
  auto env = *ChainCmdp::Create({});
  return RempsAlgorithm({.epsilon = epsilon, .projection = projection},
                        *ChainPolicy::Create(2, 0.2),
                        std::make_shared<ChainTransitionModel>(ChainParams{}),
                        env->spec());
}

TEST(RempsAlgorithmTest, ReportsDualDiagnosticsAndMovesTheParameters) {
  const TransitionBatch batch = ChainBatch(10'000);
  auto remps = Make(Projection::kStationary);
  const std::vector<double> theta{0.2}, omega{0.8};
  const auto result =
      remps.Step({.samples = &batch, .theta = theta, .omega = omega});
  ASSERT_TRUE(result.has_value()) << result.error().message();
  EXPECT_NEAR(result->kl, 0.01, 1e-6);
  EXPECT_GT(result->ess, 0.0);
  EXPECT_LT(result->ess, 10'000.0);
  EXPECT_TRUE(std::isfinite(result->eta));
  EXPECT_NE(result->theta[0], 0.2);
  EXPECT_NE(result->omega[0], 0.8);
}

TEST(RempsAlgorithmTest, RepsKeepsTheConfiguration) {
  const TransitionBatch batch = ChainBatch(10'000);
  auto reps = Make(Projection::kPolicyOnly);
  EXPECT_EQ(reps.name(), "reps");
  const std::vector<double> theta{0.2}, omega{0.8};
  const auto result =
      reps.Step({.samples = &batch, .theta = theta, .omega = omega});
  ASSERT_TRUE(result.has_value()) << result.error().message();
  EXPECT_EQ(result->omega[0], 0.8);
  EXPECT_NE(result->theta[0], 0.2);
}

TEST(RempsAlgorithmTest, DegenerateOrNonFiniteInputIsAnError) {
  auto remps = Make(Projection::kStationary);
  const std::vector<double> theta{0.2}, omega{0.8};
  const TransitionBatch empty(2, 1, 10);
  EXPECT_THAT(remps.Step({.samples = &empty, .theta = theta, .omega = omega}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(remps.Step({.samples = nullptr, .theta = theta, .omega = omega}),
              HasError(ErrorCode::kInvalidArgument));
  TransitionBatch poisoned(2, 1, 3);
  const std::vector<double> s0{1, 0}, s1{0, 1}, a{0};
  poisoned.Append(s0, a, s1, 0.0, DoneFlag::kRunning, 0, -0.1);
  poisoned.Append(s1, a, s1, NAN, DoneFlag::kRunning, 0, -0.1);
  poisoned.Append(s1, a, s1, 10.0, DoneFlag::kRunning, 0, -0.1);
  const auto result =
      remps.Step({.samples = &poisoned, .theta = theta, .omega = omega});
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().message().find("not finite"), std::string::npos);
  const std::vector<double> bad_theta{1.5};
  const TransitionBatch batch = ChainBatch(100);
  EXPECT_THAT(
      remps.Step({.samples = &batch, .theta = bad_theta, .omega = omega}),
      HasError(ErrorCode::kOutOfRange));
}

}  // namespace
}  // namespace remps
