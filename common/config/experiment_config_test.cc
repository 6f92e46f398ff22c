#include "common/config/experiment_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace remps {
namespace {

constexpr char kValid[] = R"pb(
  name: "chain-remps"
  environment {
    chain { slip_ratio_k: 0.5 }
    initial_omega: 0.8
  }
  policy { chain { initial_theta: 0.2 } }
  algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATIONARY } }
  transitions_per_iteration: 10000
  iterations: 30
  seed: 4
)pb";

std::string ErrorOf(const std::string& text) {
  const auto parsed = ParseExperimentConfig(text, "test.txt");
  if (!parsed) return parsed.error().message();
  const Status valid = ValidateExperimentConfig(*parsed);
  return valid ? "" : valid.error().message();
}

TEST(ExperimentConfigTest, ParsesAValidConfig) {
  const auto config = ParseExperimentConfig(kValid, "test.txt");
  ASSERT_TRUE(config.has_value()) << config.error().message();
  EXPECT_TRUE(ValidateExperimentConfig(*config).has_value());
  EXPECT_EQ(config->environment().initial_omega(0), 0.8);
  EXPECT_EQ(config->algorithm().remps().epsilon(), 0.01);
  EXPECT_EQ(config->seed(), 4u);
}

TEST(ExperimentConfigTest, UnknownFieldIsNamedWithItsLine) {
  const std::string error = ErrorOf("name: \"x\"\nbogus_field: 3\n");
  EXPECT_NE(error.find("test.txt:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("bogus_field"), std::string::npos) << error;
}

TEST(ExperimentConfigTest, AMistypedFieldGetsADidYouMean) {
  EXPECT_NE(ErrorOf("name: \"x\"\ntransitions_per_iteraton: 3\n")
                .find("; did you mean 'transitions_per_iteration'?"),
            std::string::npos);
  // Inside a nested message, from that message's fields.
  EXPECT_NE(ErrorOf("name: \"x\"\nalgorithm { remps { epsilom: 0.1 } }\n")
                .find("did you mean 'epsilon'?"),
            std::string::npos)
      << ErrorOf("name: \"x\"\nalgorithm { remps { epsilom: 0.1 } }\n");
  // Nothing close: no guess.
  EXPECT_EQ(ErrorOf("name: \"x\"\nbogus_field: 3\n").find("did you mean"),
            std::string::npos);
}

TEST(ExperimentConfigTest, MalformedValueNamesTheField) {
  const std::string error = ErrorOf("name: \"x\"\niterations: many\n");
  EXPECT_NE(error.find("test.txt:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("iterations"), std::string::npos) << error;
}

TEST(ExperimentConfigTest, UnbalancedBracesAreReported) {
  EXPECT_NE(ErrorOf("name: \"x\" environment { chain {}\n").find("test.txt:"),
            std::string::npos);
}

TEST(ExperimentConfigTest, ValidationNamesTheFieldPath) {
  std::string text = kValid;
  EXPECT_NE(ErrorOf(std::string(text).replace(text.find("epsilon: 0.01"), 13,
                                              "epsilon: -1"))
                .find("algorithm.remps.epsilon"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(text).replace(
                        text.find("projection: PROJECTION_STATIONARY"), 33, ""))
                .find("algorithm.remps.projection is required"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(text).replace(text.find("initial_theta: 0.2"),
                                              18, "initial_theta: 1.5"))
                .find("policy.chain.initial_theta"),
            std::string::npos);
  EXPECT_NE(ErrorOf(std::string(text).replace(text.find("initial_omega: 0.8"),
                                              18, "initial_omega: nan"))
                .find("environment.initial_omega[0]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("name: \"x\"").find("environment is required"),
            std::string::npos);
}

TEST(ExperimentConfigTest, EpisodeBudgetIsExclusiveAndSizesTheCapacity) {
  EXPECT_NE(ErrorOf(std::string(kValid) + "episodes_per_iteration: 20")
                .find("not both"),
            std::string::npos);
  std::string episodes(kValid);
  episodes.replace(episodes.find("transitions_per_iteration: 10000"), 32,
                   "episodes_per_iteration: 0");
  EXPECT_NE(ErrorOf(episodes).find("episodes_per_iteration must be in"),
            std::string::npos);
  episodes.replace(episodes.find("episodes_per_iteration: 0"), 25,
                   "episodes_per_iteration: 20");
  const auto config = ParseExperimentConfig(episodes, "test");
  ASSERT_TRUE(config.has_value());
  ASSERT_TRUE(ValidateExperimentConfig(*config).has_value());
  EXPECT_EQ(TransitionBudget(*config, 500), 20u * 500u);
  EXPECT_EQ(EpisodeLimit(*config), 20u);
  const auto plain = ParseExperimentConfig(kValid, "test");
  EXPECT_EQ(TransitionBudget(*plain, 500), 10000u);
  EXPECT_EQ(EpisodeLimit(*plain), 0u);
}

TEST(ExperimentConfigTest,
     LoadReportsMissingFilesAndPrefixesErrorsWithThePath) {
  const auto missing = LoadExperimentConfig("/nonexistent/remps.txt");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().code(), ErrorCode::kNotFound);
  // A device is not a config, however long one waits for its end.
  const auto device = LoadExperimentConfig("/dev/zero");
  ASSERT_FALSE(device.has_value());
  EXPECT_NE(device.error().message().find("is a device"), std::string::npos);

  const auto path =
      std::filesystem::temp_directory_path() /
      ("remps_config_test_" + std::to_string(::getpid()) + ".txt");
  {
    std::ofstream out(path);
    out << "name: \"x\"\n";
  }
  const auto invalid = LoadExperimentConfig(path);
  std::filesystem::remove(path);
  ASSERT_FALSE(invalid.has_value());
  EXPECT_EQ(invalid.error().message().rfind(path.string(), 0), 0u);
}

TEST(ExperimentConfigTest, ARunNameCannotLeaveTheRunsDirectory) {
  std::string text = kValid;
  for (const char* name : {"../../escape", "a/b", "..", ".", "with space"}) {
    const std::string bad =
        std::string(text).replace(text.find("chain-remps"), 11, name);
    EXPECT_NE(ErrorOf(bad).find("name must be"), std::string::npos) << name;
  }
  EXPECT_EQ(ErrorOf(std::string(text).replace(text.find("chain-remps"), 11,
                                              "chain_remps.v2")),
            "");
}

TEST(ExperimentConfigTest, ABudgetBelowTheFloorIsRefused) {
  const std::string text = kValid;
  const auto with_budget = [&](uint64_t n) {
    return std::string(text).replace(
        text.find("transitions_per_iteration: 10000"), 32,
        "transitions_per_iteration: " + std::to_string(n));
  };
  for (uint64_t n : {uint64_t{1}, uint64_t{2}, uint64_t{3},
                     kMinTransitionsPerIteration - 1}) {
    EXPECT_NE(ErrorOf(with_budget(n))
                  .find("transitions_per_iteration must be at least 100, got " +
                        std::to_string(n)),
              std::string::npos)
        << n;
  }
  EXPECT_EQ(ErrorOf(with_budget(kMinTransitionsPerIteration)), "");
}

TEST(ExperimentConfigTest, AModelRefitNeedsALearnedModelThatTheAlgorithmUses) {
  const std::string base = R"pb(
    name: "cartpole"
    environment { cartpole {} }
    policy { linear_softmax {} }
  )pb";
  const std::string kernel =
      "algorithm { remps { projection: PROJECTION_STATE_KERNEL } }";
  const std::string learned = R"pb(learned_model_path: "m.pb")pb";
  const auto with = [&](const std::string& algorithm,
                        const std::string& model) {
    return ErrorOf(base + algorithm + " model { " + model + " }");
  };
  EXPECT_EQ(with(kernel, learned + " refit { every: 5 }"), "");
  EXPECT_EQ(with("algorithm { gpomdp {} }", learned + " refit {}"), "");
  EXPECT_NE(with(kernel, "refit {}").find("needs model.learned_model_path"),
            std::string::npos);
  EXPECT_NE(with("algorithm { reps {} }", learned + " refit {}")
                .find("algorithms that use a learned model"),
            std::string::npos);
  EXPECT_NE(with(kernel, learned + " refit { every: 1 }")
                .find("model.refit.every must be at least 2"),
            std::string::npos);
  EXPECT_EQ(
      with(kernel, learned + R"pb(refit { every: 2 initial_data: "d" })pb"),
      "");
  EXPECT_NE(with(kernel, learned + " refit { window_transitions: 0 }")
                .find("window_transitions must be positive"),
            std::string::npos);
  EXPECT_NE(with(kernel, learned + " refit { learning_rate: -1 }")
                .find("model.refit.learning_rate must be finite and > 0"),
            std::string::npos);
}

}  // namespace
}  // namespace remps
