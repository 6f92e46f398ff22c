#include "learner/remps/projected_reward.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/policy/chain_policy.h"

namespace remps {
namespace {

// log P_ω(s'|s, a) = ω s'_0 + const: the ratio between two ω is exp(Δω s'_0).
class TiltedModel final : public TransitionModel {
 public:
  int state_dim() const override { return 1; }
  int action_dim() const override { return 1; }
  int configuration_dim() const override { return 1; }
  double LogDensity(std::span<const double>, std::span<const double>,
                    std::span<const double> s_next,
                    std::span<const double> omega) const override {
    return omega[0] * s_next[0] - 3.0;
  }
  double LogDensityGradient(std::span<const double> s,
                            std::span<const double> a,
                            std::span<const double> s_next,
                            std::span<const double> omega,
                            std::span<double> grad) const override {
    grad[0] = s_next[0];
    return LogDensity(s, a, s_next, omega);
  }
};

// Two transitions from one state, drawn with probability 1/2 each: action 0
// to s' = 0 with reward 1, action 1 to s' = 1 with reward 3.
TransitionBatch TwoTransitions() {
  TransitionBatch batch(1, 1, 2);
  const std::vector<double> s{0.0};
  batch.Append(s, std::vector<double>{0}, std::vector<double>{0}, 1.0,
               DoneFlag::kRunning, 0, std::log(0.5));
  batch.Append(s, std::vector<double>{1}, std::vector<double>{1}, 3.0,
               DoneFlag::kRunning, 0, std::log(0.5));
  return batch;
}

TEST(ProjectedRewardTest, ReweightsByThePolicyAndTheModelRatios) {
  const TransitionBatch batch = TwoTransitions();
  const TiltedModel model;
  const std::vector<double> omega{0.0};
  // Unchanged parameters: the plain mean.
  auto same = *ChainPolicy::Create(1, 0.5);
  EXPECT_NEAR(ProjectedRewardMean(batch, *same, &model, omega, omega), 2.0,
              1e-6);
  // π'(a0) = 0.8: weights 0.8/0.5 and 0.2/0.5, so 0.8·1 + 0.2·3.
  auto tilted = *ChainPolicy::Create(1, 0.8);
  EXPECT_NEAR(ProjectedRewardMean(batch, *tilted, &model, omega, omega), 1.4,
              1e-6);
  // ω' = log 3 triples the second transition's model weight: (1 + 3·3) / 4.
  const std::vector<double> moved{std::log(3.0)};
  EXPECT_NEAR(ProjectedRewardMean(batch, *same, &model, omega, moved), 2.5,
              1e-6);
  // Without a model only the policy ratio applies.
  EXPECT_NEAR(ProjectedRewardMean(batch, *same, nullptr, omega, moved), 2.0,
              1e-6);
  // A policy that gives every sampled action probability zero leaves no
  // weight.
  TransitionBatch zeros(1, 1, 1);
  zeros.Append(std::vector<double>{0}, std::vector<double>{1},
               std::vector<double>{0}, 1.0, DoneFlag::kRunning, 0,
               std::log(0.5));
  auto only_a0 = *ChainPolicy::Create(1, 1.0);
  EXPECT_TRUE(
      std::isnan(ProjectedRewardMean(zeros, *only_a0, &model, omega, omega)));
}

}  // namespace
}  // namespace remps
