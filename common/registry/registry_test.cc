#include "common/registry/registry.h"

#include <gtest/gtest.h>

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
  EXPECT_FALSE(outside.has_value());
}

TEST(RegistryTest, TheRacingTaskHasNoExactModelAndSaysWhatToDo) {
  const auto model = MakeExactModel(Environment("racing {}"));
  ASSERT_FALSE(model.has_value());
  EXPECT_NE(model.error().message().find("model.learned_model_path"),
            std::string::npos);
}

}  // namespace
}  // namespace remps
