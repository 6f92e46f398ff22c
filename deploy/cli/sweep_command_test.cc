#include "deploy/cli/sweep_command.h"

#include <gtest/gtest.h>

#include "common/base/status_matchers.h"
#include "common/config/experiment_config.h"
#include "common/registry/registry.h"

namespace remps {
namespace {

config::ExperimentConfig ChainConfig() {
  return *ParseExperimentConfig(R"(
    name: "sweep"
    environment { chain {} initial_omega: 0.8 }
    policy { chain { initial_theta: 0.2 } }
    algorithm { gpomdp {} }
  )",
                                "test");
}

TEST(SweepTest, ReturnsMatchTheChainsExactAverageReward) {
  const auto config = ChainConfig();
  const std::vector<double> theta = {0.7};
  const auto rows =
      SweepConfigurations(config, theta, {{0.1}, {0.5}, {0.9}}, 200, 4);
  ASSERT_TRUE(rows.has_value()) << rows.error().message();
  ASSERT_EQ(rows->size(), 3u);
  for (const SweepRow& row : *rows) {
    config::EnvironmentConfig env = config.environment();
    const auto j = ExactAverageReward(env, theta, row.omega);
    ASSERT_TRUE(j.has_value());
    // 500-step episodes: the mean return per step is J within the CI.
    EXPECT_NEAR(row.return_mean / row.length_mean, *j,
                3 * row.return_ci95 / row.length_mean + 0.05)
        << "omega " << row.omega[0];
    EXPECT_EQ(row.episodes, 200u);
  }
  EXPECT_NE((*rows)[0].return_mean, (*rows)[2].return_mean);
}

TEST(SweepTest, ConfigurationsAndParametersOutsideTheirSpaceAreRejected) {
  const auto config = ChainConfig();
  const std::vector<double> theta = {0.7};
  const auto outside =
      SweepConfigurations(config, theta, {{0.5}, {1.5}}, 10, 1);
  ASSERT_FALSE(outside.has_value());
  const std::vector<double> bad_theta = {0.1, 0.2};
  EXPECT_THAT(SweepConfigurations(config, bad_theta, {{0.5}}, 10, 1),
              HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps
