#include "common/registry/registry.h"

#include <gtest/gtest.h>

#include "common/base/status_matchers.h"
#include "common/config/experiment_config.h"

namespace remps {
namespace {

config::EnvironmentConfig Environment(const std::string& text) {
  const auto config = ParseExperimentConfig(
      "name: \"x\" environment { " + text +
          " } policy { gaussian {} } algorithm { reps {} }",
      "test");
  EXPECT_TRUE(config.has_value());
  return config->environment();
}

TEST(RegistryTest, TheRacingTaskIsBuiltFromAShippedTrackOrAFile) {
  const auto shipped =
      MakeEnvironment(Environment("racing { track: \"fast\" }"));
  ASSERT_TRUE(shipped.has_value()) << shipped.error().message();
  EXPECT_EQ((*shipped)->spec().name, "racing");
  EXPECT_EQ((*shipped)->spec().max_episode_steps, 2500);
  const auto defaulted =
      MakeEnvironment(Environment("racing { max_steps: 300 } initial_omega: "
                                  "[1, 0, 0.5, 0.5, 0.5, 0.5, 0.5]"));
  ASSERT_TRUE(defaulted.has_value()) << defaulted.error().message();
  EXPECT_EQ((*defaulted)->spec().max_episode_steps, 300);
  EXPECT_EQ((*defaulted)->configuration()[0], 1.0);

  const auto missing =
      MakeEnvironment(Environment("racing { track: \"/nonexistent/t.txt\" }"));
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().message().find("environment.racing.track"),
            std::string::npos);
  EXPECT_FALSE(MakeEnvironment(Environment("racing { track: \"monza\" }")));
  const auto outside = MakeEnvironment(
      Environment("racing {} initial_omega: [2, 0, 0, 0, 0, 0, 0]"));
  EXPECT_THAT(outside, HasError(ErrorCode::kOutOfRange));
}

// An episode bound past what an int holds is named with its own value, not
// the wrapped one ("must be positive, got -1").
TEST(RegistryTest, AnEpisodeLengthTooLargeIsRefusedWithItsValue) {
  EXPECT_THAT(
      MakeEnvironment(Environment("chain { episode_length: 4294967295 }")),
      HasError(ErrorCode::kOutOfRange,
               "episode_length must be in [1, 1000000], got "
               "4294967295"));
  EXPECT_THAT(
      MakeEnvironment(Environment("cartpole { max_steps: 4294967295 }")),
      HasError(ErrorCode::kOutOfRange,
               "max_steps must be in [1, 1000000], got 4294967295"));
  EXPECT_THAT(MakeEnvironment(Environment("chain { episode_length: 0 }")),
              HasError(ErrorCode::kOutOfRange, "got 0"));
  EXPECT_TRUE(MakeEnvironment(Environment("cartpole { max_steps: 1000000 }")));
}

TEST(RegistryTest, TheScrBridgeIsBuiltForLoopbackServersOnly) {
  const auto bridge = MakeEnvironment(
      Environment("scr { port: 3101 max_steps: 400 } initial_omega: "
                  "[0.2, 0.2, 0.2, 0.2, 0.2, 0.2, 0.2]"));
  ASSERT_TRUE(bridge.has_value()) << bridge.error().message();
  EXPECT_EQ((*bridge)->spec().observation_space.dim(), 29);
  EXPECT_EQ((*bridge)->spec().action_space.dim(), 2);
  EXPECT_EQ((*bridge)->spec().max_episode_steps, 400);
  EXPECT_EQ((*bridge)->configuration()[0], 0.2);
  EXPECT_NE((*bridge)->spec().name.find("127.0.0.1:3101"), std::string::npos);

  const auto remote =
      MakeEnvironment(Environment("scr { host: \"192.168.0.7\" }"));
  ASSERT_FALSE(remote.has_value());
  EXPECT_NE(remote.error().message().find("loopback"), std::string::npos);
  for (const char* bad : {"scr { port: 0 }", "scr { port: 70000 }",
                          "scr { timeout_ms: 0 }", "scr { max_steps: 0 }"}) {
    const auto config = ParseExperimentConfig(
        std::string("name: \"x\" environment { ") + bad +
            " } policy { gaussian {} } algorithm { reps {} }",
        "test");
    ASSERT_TRUE(config.has_value());
    const Status valid = ValidateExperimentConfig(*config);
    ASSERT_FALSE(valid.has_value()) << bad;
    EXPECT_NE(valid.error().message().find("environment.scr"),
              std::string::npos)
        << valid.error().message();
  }
}

TEST(RegistryTest, TheRacingTaskHasNoExactModelAndSaysWhatToDo) {
  const auto model = MakeExactModel(Environment("racing {}"));
  ASSERT_FALSE(model.has_value());
  EXPECT_NE(model.error().message().find("model.learned_model_path"),
            std::string::npos);
}

}  // namespace
}  // namespace remps
