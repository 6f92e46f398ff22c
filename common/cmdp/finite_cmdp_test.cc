#include "common/cmdp/finite_cmdp.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

namespace remps {
namespace {

// A 3-state, 2-action CMDP with random-looking but fixed tables.
FiniteCmdp ThreeStateCmdp() {
  FiniteCmdp cmdp;
  cmdp.num_states = 3;
  cmdp.num_actions = 2;
  Eigen::MatrixXd p0(3, 3), p1(3, 3), r0(3, 3), r1(3, 3);
  p0 << 0.5, 0.3, 0.2, 0.1, 0.6, 0.3, 0.2, 0.2, 0.6;
  p1 << 0.1, 0.1, 0.8, 0.7, 0.2, 0.1, 0.3, 0.3, 0.4;
  r0 << 1, 0, 2, 0, 3, 1, 2, 2, 0;
  r1 << 0, 1, 5, 1, 0, 0, 4, 1, 1;
  cmdp.transition = {p0, p1};
  cmdp.reward = {r0, r1};
  cmdp.initial = Eigen::Vector3d(1, 0, 0);
  return cmdp;
}

TabularPolicy MixedPolicy() {
  TabularPolicy pi(3, 2);
  pi << 0.3, 0.7, 0.5, 0.5, 0.9, 0.1;
  return pi;
}

TEST(FiniteCmdpTest, StationaryDistributionIsAFixedPoint) {
  const FiniteCmdp cmdp = ThreeStateCmdp();
  const Eigen::MatrixXd k = StateKernel(cmdp, MixedPolicy());
  const auto mu = StationaryDistribution(k);
  ASSERT_TRUE(mu.has_value());
  EXPECT_NEAR(mu->sum(), 1.0, 1e-12);
  EXPECT_LT((k.transpose() * *mu - *mu).norm(), 1e-12);
  // Same as the limit of the power iteration from any start.
  Eigen::VectorXd power = cmdp.initial;
  for (int i = 0; i < 500; ++i) power = k.transpose() * power;
  EXPECT_LT((power - *mu).norm(), 1e-10);
}

TEST(FiniteCmdpTest, StationaryDistributionRejectsSeveralRecurrentClasses) {
  const auto mu = StationaryDistribution(Eigen::MatrixXd::Identity(2, 2));
  ASSERT_FALSE(mu.has_value());
  EXPECT_EQ(mu.error().code(), ErrorCode::kNotIdentifiable);
}

TEST(FiniteCmdpTest, DiscountedValuesSatisfyBellmanEquations) {
  const FiniteCmdp cmdp = ThreeStateCmdp();
  const TabularPolicy pi = MixedPolicy();
  const double gamma = 0.9;
  const auto values = EvaluatePolicy(cmdp, pi, gamma);
  ASSERT_TRUE(values.has_value());
  for (int s = 0; s < 3; ++s) {
    // v(s) = Σ_a π(a|s) q(s,a), q(s,a) = Σ_s' P(s'|s,a) u(s,a,s').
    EXPECT_NEAR(values->v(s), pi.row(s).dot(values->q.row(s)), 1e-10);
    for (int a = 0; a < 2; ++a) {
      double q = 0;
      for (int next = 0; next < 3; ++next) {
        const double u = cmdp.reward[a](s, next) + gamma * values->v(next);
        EXPECT_NEAR(values->u[a](s, next), u, 1e-10);
        q += cmdp.transition[a](s, next) * u;
      }
      EXPECT_NEAR(values->q(s, a), q, 1e-10);
    }
  }
}

TEST(FiniteCmdpTest, DiscountedDistributionSumsToOneAndGivesTheReturn) {
  const FiniteCmdp cmdp = ThreeStateCmdp();
  const TabularPolicy pi = MixedPolicy();
  const double gamma = 0.8;
  const auto d = DiscountedStateDistribution(cmdp, pi, gamma);
  const auto values = EvaluatePolicy(cmdp, pi, gamma);
  ASSERT_TRUE(d.has_value() && values.has_value());
  EXPECT_NEAR(d->sum(), 1.0, 1e-12);
  // v(μ₀) = Σ_s d(s) r^π(s) / (1 − γ).
  EXPECT_NEAR(cmdp.initial.dot(values->v),
              d->dot(ExpectedReward(cmdp, pi)) / (1 - gamma), 1e-10);
}

TEST(FiniteCmdpTest, ValueIterationFindsTheBestDeterministicPolicy) {
  const FiniteCmdp cmdp = ThreeStateCmdp();
  const double gamma = 0.9;
  const auto vi = ValueIteration(cmdp, gamma, 1e-12, 10'000);
  ASSERT_TRUE(vi.has_value());
  // Exhaustive search over the 2^3 deterministic policies.
  double best = -1e300;
  for (int code = 0; code < 8; ++code) {
    TabularPolicy pi = TabularPolicy::Zero(3, 2);
    for (int s = 0; s < 3; ++s) pi(s, (code >> s) & 1) = 1;
    best = std::max(best, EvaluatePolicy(cmdp, pi, gamma)->v.sum());
  }
  EXPECT_NEAR(vi->v.sum(), best, 1e-9);
  EXPECT_NEAR(EvaluatePolicy(cmdp, vi->greedy_policy, gamma)->v.sum(), best,
              1e-9);
}

TEST(FiniteCmdpTest, BadInputGivesErrors) {
  FiniteCmdp cmdp = ThreeStateCmdp();
  EXPECT_THAT(EvaluatePolicy(cmdp, MixedPolicy(), 1.0),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(EvaluatePolicy(cmdp, TabularPolicy::Ones(2, 2), 0.5),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ValueIteration(cmdp, 0.9, 1e-12, 1),
              HasError(ErrorCode::kNumerical));
  cmdp.transition[0](0, 0) = 0.9;  // the row no longer sums to one
  const auto j = AverageReward(cmdp, MixedPolicy());
  ASSERT_FALSE(j.has_value());
  EXPECT_NE(j.error().message().find("action 0, state 0"), std::string::npos);
}

}  // namespace
}  // namespace remps
