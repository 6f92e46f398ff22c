#include "learner/baselines/spmi.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/cmdp/chain.h"
#include "common/policy/chain_policy.h"

namespace remps {
namespace {

constexpr double kGamma = 0.99;

std::unique_ptr<SpmiAlgorithm> MakeSpmi(SpmiVariant variant) {
  const ChainParams params;
  auto env = *ChainCmdp::Create(params);
  auto made = SpmiAlgorithm::Create(
      {.variant = variant, .discount = kGamma}, *ChainPolicy::Create(2, 0.5),
      [params](std::span<const double> omega) {
        return ChainFiniteCmdp(params, omega[0]);
      },
      env->spec());
  EXPECT_TRUE(made.has_value()) << made.error().message();
  return std::move(*made);
}

double Performance(double theta, double omega) {
  return *DiscountedPerformance(ChainFiniteCmdp(ChainParams{}, omega),
                                ChainPolicyTable(theta), kGamma);
}

class SpmiVariantTest : public ::testing::TestWithParam<SpmiVariant> {};

TEST_P(SpmiVariantTest, BoundDrivenStepsNeverDecreasePerformance) {
  auto spmi = MakeSpmi(GetParam());
  for (const auto& start :
       {std::vector<double>{0.2, 0.8}, std::vector<double>{0.5, 0.4},
        std::vector<double>{0.9, 0.7}}) {
    std::vector<double> theta{start[0]}, omega{start[1]};
    double j = Performance(theta[0], omega[0]);
    double first_j = j;
    for (uint64_t k = 0; k < 300; ++k) {
      const auto result =
          spmi->Step({.theta = theta, .omega = omega, .iteration = k});
      ASSERT_TRUE(result.has_value()) << result.error().message();
      theta = result->theta;
      omega = result->omega;
      const double next = Performance(theta[0], omega[0]);
      ASSERT_GE(next, j - 1e-9) << result->description << " at iteration " << k;
      j = next;
    }
    EXPECT_GT(j, first_j) << "no progress from " << start[0] << ", "
                          << start[1];
  }
}

TEST_P(SpmiVariantTest, TheBoundIsALowerBoundOnTheImprovement) {
  auto spmi = MakeSpmi(GetParam());
  for (double theta = 0.05; theta < 1; theta += 0.15) {
    for (double omega = 0.05; omega < 1; omega += 0.15) {
      const auto step = spmi->BoundStep(theta, omega, true, true);
      ASSERT_TRUE(step.has_value());
      const double gain = Performance(step->theta[0], step->omega[0]) -
                          Performance(theta, omega);
      EXPECT_GE(gain, step->bound - 1e-9) << theta << ", " << omega;
      EXPECT_GE(step->bound, 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllVariants, SpmiVariantTest,
                         ::testing::Values(SpmiVariant::kSpmi,
                                           SpmiVariant::kSpmiSup,
                                           SpmiVariant::kSpmiAlt,
                                           SpmiVariant::kSpiSmi,
                                           SpmiVariant::kSmiSpi));

TEST(SpmiTest, AlternatingVariantMovesOneComponentPerStep) {
  auto spmi = MakeSpmi(SpmiVariant::kSpmiAlt);
  const std::vector<double> theta{0.5}, omega{0.4};
  const auto even =
      spmi->Step({.theta = theta, .omega = omega, .iteration = 0});
  const auto odd = spmi->Step({.theta = theta, .omega = omega, .iteration = 1});
  ASSERT_TRUE(even.has_value() && odd.has_value());
  EXPECT_EQ(even->omega[0], 0.4);
  EXPECT_NE(even->theta[0], 0.5);
  EXPECT_EQ(odd->theta[0], 0.5);
  EXPECT_NE(odd->omega[0], 0.4);
}

TEST(SpmiTest, RejectsABadDiscount) {
  const ChainParams params;
  auto env = *ChainCmdp::Create(params);
  EXPECT_FALSE(SpmiAlgorithm::Create(
                   {.discount = 1.0}, *ChainPolicy::Create(2, 0.5),
                   [params](std::span<const double> w) {
                     return ChainFiniteCmdp(params, w[0]);
                   },
                   env->spec())
                   .has_value());
}

}  // namespace
}  // namespace remps
