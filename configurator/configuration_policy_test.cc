#include "configurator/configuration_policy.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

const ConfigurationSpace kSpace{.names = {"force", "wing"},
                                .low = {0, 0},
                                .high = {30, 1},
                                .default_value = {8, 0.5}};

ConfigurationMessage Proposal(std::vector<double> omega) {
  return {.run_id = "r", .version = 3, .omega = std::move(omega)};
}

TEST(ConfigurationPolicyTest, AppliesAValidProposalAsIs) {
  const auto applied =
      Decide({.space = kSpace}, Proposal({7.5, 0.4}), {8, 0.5});
  EXPECT_EQ(applied.outcome, ConfigurationMessage::Outcome::kApplied);
  EXPECT_EQ(applied.omega, (std::vector<double>{7.5, 0.4}));
  EXPECT_EQ(applied.version, 3u);
}

TEST(ConfigurationPolicyTest, ClipsToBoundsRateLimitsAndFrozenDimensions) {
  const ConfigurationPolicy policy{
      .space = kSpace, .max_change = {1.0, 0}, .frozen = {false, true}};
  const auto applied = Decide(policy, Proposal({4.0, 0.9}), {8, 0.5});
  EXPECT_EQ(applied.outcome, ConfigurationMessage::Outcome::kClipped);
  EXPECT_EQ(applied.omega, (std::vector<double>{7.0, 0.5}));
  EXPECT_NE(applied.reason.find("force limited"), std::string::npos);
  EXPECT_NE(applied.reason.find("wing is frozen"), std::string::npos);
  const auto bounded = Decide({.space = kSpace}, Proposal({31, -1}), {8, 0.5});
  EXPECT_EQ(bounded.omega, (std::vector<double>{30, 0}));
}

TEST(ConfigurationPolicyTest,
     RejectsMalformedProposalsAndKeepsTheCurrentOmega) {
  const auto wrong_size = Decide({.space = kSpace}, Proposal({1.0}), {8, 0.5});
  EXPECT_EQ(wrong_size.outcome, ConfigurationMessage::Outcome::kRejected);
  EXPECT_EQ(wrong_size.omega, (std::vector<double>{8, 0.5}));
  const auto nan = Decide({.space = kSpace}, Proposal({NAN, 0.5}), {8, 0.5});
  EXPECT_EQ(nan.outcome, ConfigurationMessage::Outcome::kRejected);
  EXPECT_NE(nan.reason.find("not finite"), std::string::npos);
}

TEST(ConfigurationPolicyTest, PolicyFromConfigChecksItsFields) {
  config::ConfiguratorConfig config;
  config.add_max_change(1.0);
  config.add_max_change(0);
  config.add_frozen(1);
  const auto policy = MakeConfigurationPolicy(config, kSpace);
  ASSERT_TRUE(policy.has_value()) << policy.error().message();
  EXPECT_EQ(policy->max_change, (std::vector<double>{1.0, 0}));
  EXPECT_EQ(policy->frozen, (std::vector<bool>{false, true}));

  config::ConfiguratorConfig short_change;
  short_change.add_max_change(1.0);
  const auto wrong_length = MakeConfigurationPolicy(short_change, kSpace);
  ASSERT_FALSE(wrong_length.has_value());
  EXPECT_NE(wrong_length.error().message().find("max_change"),
            std::string::npos);
  config::ConfiguratorConfig outside;
  outside.add_frozen(2);
  EXPECT_THAT(MakeConfigurationPolicy(outside, kSpace),
              HasError(ErrorCode::kOutOfRange));
}

}  // namespace
}  // namespace remps
