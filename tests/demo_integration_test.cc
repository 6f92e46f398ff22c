// The README's main job, run in-process: the demonstration must simulate both
// environments and agree with the exact average reward where it is known.

#include <gtest/gtest.h>

#include "deploy/cli/demo.h"

#include "common/base/status_matchers.h"

namespace remps {
namespace {

TEST(DemoIntegrationTest, ChainMatchesExactJAndCartPoleRuns) {
  const auto reports = RunDemo({.transitions = 200'000, .seed = 3});
  ASSERT_TRUE(reports.has_value()) << reports.error().ToString();
  ASSERT_EQ(reports->size(), 2u);
  const DemoStats& chain = (*reports)[0];
  EXPECT_EQ(chain.environment, "chain");
  ASSERT_TRUE(chain.exact_average_reward.has_value());
  // J(0.2, 0.8) = 2.3456; episodes start in s0, which lowers the first step's
  // reward, so allow that bias (≤ 10/500) on top of the sampling error.
  EXPECT_NEAR(chain.mean_reward, *chain.exact_average_reward,
              6 * chain.reward_standard_error + 0.02);
  EXPECT_EQ(chain.episodes_finished, 400u);
  EXPECT_DOUBLE_EQ(chain.mean_episode_length, 500.0);

  const DemoStats& cartpole = (*reports)[1];
  EXPECT_EQ(cartpole.environment, "cartpole");
  EXPECT_FALSE(cartpole.exact_average_reward.has_value());
  EXPECT_GT(cartpole.episodes_finished, 0u);
  EXPECT_LE(cartpole.mean_episode_length, 200.0);
  EXPECT_EQ(cartpole.omega, std::vector<double>{8.0});
}

TEST(DemoIntegrationTest, BadFlagsAreRejectedWithAClearMessage) {
  const auto unknown = ParseDemoOptions({"--episodes", "3"});
  ASSERT_FALSE(unknown.has_value());
  EXPECT_EQ(unknown.error().code(), ErrorCode::kInvalidArgument);
  EXPECT_NE(unknown.error().message().find("--episodes"), std::string::npos);
  for (const char* value : {"-5", "12abc", "1", "100000001"}) {
    const auto bad = ParseDemoOptions({"--transitions", value});
    ASSERT_FALSE(bad.has_value()) << value;
    EXPECT_EQ(bad.error().code(), ErrorCode::kInvalidArgument);
    EXPECT_NE(bad.error().message().find("--transitions"), std::string::npos)
        << bad.error().message();
  }
  EXPECT_THAT(ParseDemoOptions({"--seed"}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_TRUE(
      ParseDemoOptions({"--transitions", "1000", "--seed", "9"}).has_value());
}

}  // namespace
}  // namespace remps
