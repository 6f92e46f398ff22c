#include "common/config/overrides.h"

#include "common/base/status_matchers.h"

#include <gtest/gtest.h>

#include "experiment.pb.h"

namespace remps {
namespace {

TEST(OverridesTest, SetsScalarsNestedFieldsEnumsAndLists) {
  config::ExperimentConfig config;
  ASSERT_TRUE(ApplyOverride("seed=7", config).has_value());
  ASSERT_TRUE(
      ApplyOverride("algorithm.remps.epsilon=0.05", config).has_value());
  ASSERT_TRUE(
      ApplyOverride("algorithm.remps.projection=PROJECTION_DISJOINT", config)
          .has_value());
  ASSERT_TRUE(
      ApplyOverride("environment.initial_omega=0.25, 0.5", config).has_value());
  ASSERT_TRUE(ApplyOverride("name = tuned", config).has_value());
  EXPECT_EQ(config.seed(), 7u);
  EXPECT_EQ(config.algorithm().remps().epsilon(), 0.05);
  EXPECT_EQ(config.algorithm().remps().projection(),
            config::PROJECTION_DISJOINT);
  ASSERT_EQ(config.environment().initial_omega_size(), 2);
  EXPECT_EQ(config.environment().initial_omega(1), 0.5);
  EXPECT_EQ(config.name(), "tuned");
}

TEST(OverridesTest, AMapsEntryIsNamedByItsKey) {
  config::ExperimentConfig config;
  auto& params =
      *config.mutable_environment()->mutable_registered()->mutable_params();
  params["step_wait_ms"] = 1;
  params["episode_length"] = 50;
  ASSERT_TRUE(
      ApplyOverride("environment.registered.params.step_wait_ms=10", config)
          .has_value());
  ASSERT_TRUE(ApplyOverride("environment.registered.params.noise_std=0.5",
                            config)
                  .has_value());
  ASSERT_TRUE(ApplyOverride("environment.registered.options.module=my env.py",
                            config)
                  .has_value());
  const auto& registered = config.environment().registered();
  EXPECT_EQ(registered.params().at("step_wait_ms"), 10);
  EXPECT_EQ(registered.params().at("noise_std"), 0.5);
  EXPECT_EQ(registered.params().at("episode_length"), 50);
  EXPECT_EQ(registered.options().at("module"), "my env.py");
  // A bad value, or one that smuggles in another field, changes nothing.
  EXPECT_FALSE(ApplyOverride("environment.registered.params.noise_std=fast",
                             config)
                   .has_value());
  EXPECT_FALSE(ApplyOverride(
                   "environment.registered.params.noise_std=1 } seed: 9 "
                   "params { key: \"x\" value: 2",
                   config)
                   .has_value());
  EXPECT_EQ(registered.params().at("noise_std"), 0.5);
  EXPECT_FALSE(config.has_seed());
  EXPECT_EQ(registered.params().size(), 3u);
}

TEST(OverridesTest, SelectingAnotherOneofBranchReplacesTheFirst) {
  config::ExperimentConfig config;
  ASSERT_TRUE(
      ApplyOverride("algorithm.remps.epsilon=0.05", config).has_value());
  ASSERT_TRUE(
      ApplyOverride("algorithm.gpomdp.learning_rate=0.1", config).has_value());
  EXPECT_EQ(config.algorithm().kind_case(), config::AlgorithmConfig::kGpomdp);
}

TEST(OverridesTest, ErrorsNameThePathAndChangeNothing) {
  config::ExperimentConfig config;
  config.set_seed(3);
  config.mutable_environment()->add_initial_omega(0.8);
  const auto unknown = ApplyOverride("algorithm.remps.epsilom=0.1", config);
  ASSERT_FALSE(unknown.has_value());
  EXPECT_NE(unknown.error().message().find(
                "no field 'epsilom'; did you mean 'epsilon'?"),
            std::string::npos)
      << unknown.error().message();
  const auto bad_value = ApplyOverride("seed=-4", config);
  ASSERT_FALSE(bad_value.has_value());
  EXPECT_NE(bad_value.error().message().find("override seed"),
            std::string::npos);
  EXPECT_EQ(config.seed(), 3u);
  EXPECT_THAT(ApplyOverride("environment.initial_omega=0.1,abc", config),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_EQ(config.environment().initial_omega(0), 0.8);
  EXPECT_THAT(ApplyOverride("seed", config),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ApplyOverride("seed.x=1", config),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ApplyOverride("algorithm=1", config),
              HasError(ErrorCode::kInvalidArgument));
}

TEST(OverridesTest, AnOverrideSetsExactlyOneField) {
  config::ExperimentConfig config;
  config.set_seed(3);
  EXPECT_THAT(ApplyOverride("seed=1 iterations: 5", config),
              HasError(ErrorCode::kInvalidArgument, "sets more than the field"));
  EXPECT_EQ(config.seed(), 3u);
  EXPECT_FALSE(config.has_iterations());
}

}  // namespace
}  // namespace remps
