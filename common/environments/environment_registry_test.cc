#include "common/environment_registry/environment_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/registry/registry.h"

namespace remps {
namespace {

using ::testing::HasSubstr;

config::EnvironmentConfig Registered(
    const std::string& name, std::map<std::string, double> params = {},
    std::map<std::string, std::string> options = {}) {
  config::EnvironmentConfig env;
  env.mutable_registered()->set_name(name);
  for (const auto& [k, v] : params) {
    (*env.mutable_registered()->mutable_params())[k] = v;
  }
  for (const auto& [k, v] : options) {
    (*env.mutable_registered()->mutable_options())[k] = v;
  }
  return env;
}

TEST(EnvironmentRegistryTest, EveryEnvironmentOfTheTreeIsRegistered) {
  const std::vector<std::string> names = RegisteredEnvironmentNames();
  for (const char* name :
       {"cartpole", "chain", "python", "queue", "racing", "scr"}) {
    EXPECT_NE(FindRegisteredEnvironment(name), nullptr) << name;
  }
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
}

TEST(EnvironmentRegistryTest, TypedKindsAreFoundByTheirFieldName) {
  config::EnvironmentConfig env;
  env.mutable_cartpole();
  EXPECT_EQ(EnvironmentName(env), "cartpole");
  env.mutable_racing();
  EXPECT_EQ(EnvironmentName(env), "racing");
  EXPECT_EQ(EnvironmentName(Registered("queue")), "queue");
  EXPECT_EQ(EnvironmentName(config::EnvironmentConfig()), "");
}

TEST(EnvironmentRegistryTest, DefaultsFillEveryDeclaredParameter) {
  const auto resolved =
      ResolveEnvironment(Registered("queue", {{"holding_cost", 0.25}}));
  ASSERT_TRUE(resolved) << resolved.error().message();
  EXPECT_EQ(resolved->arguments.param("holding_cost"), 0.25);
  EXPECT_EQ(resolved->arguments.param("arrival_rate"), 1.0);
  EXPECT_EQ(resolved->arguments.int_param("episode_length"), 100);
  EXPECT_EQ(resolved->arguments.params.size(),
            resolved->registration->parameters.size());
}

TEST(EnvironmentRegistryTest, BadParametersAreNamed) {
  struct Case {
    config::EnvironmentConfig env;
    std::string message;
  };
  const std::vector<Case> cases = {
      {Registered("queue", {{"holding_cots", 1}}),
       "'queue' has no parameter 'holding_cots'; its parameters are "
       "'arrival_rate'"},
      {Registered("queue", {{"arrival_rate", -1}}),
       "params[arrival_rate] must be in [0, 100], got -1"},
      {Registered("queue", {{"capacity", std::nan("")}}),
       "params[capacity] must be in"},
      {Registered("queue", {{"episode_length", 2.5}}),
       "params[episode_length] must be a whole number, got 2.5"},
      {Registered("queue", {{"min_service_rate", 2}}),
       "min_service_rate must be below max_service_rate"},
      {Registered("queue", {}, {{"path", "x"}}),
       "'queue' has no option 'path' (it takes none)"},
      {Registered("queu"), "no environment 'queu' is registered"},
      {Registered(""), "environment.registered.name is required"},
      {config::EnvironmentConfig(), "environment: choose one of"},
  };
  for (const Case& c : cases) {
    const auto resolved = ResolveEnvironment(c.env);
    ASSERT_FALSE(resolved) << c.message;
    EXPECT_THAT(resolved.error().message(), HasSubstr(c.message));
  }
}

TEST(EnvironmentRegistryTest, AnUnknownNameListsTheRegisteredOnes) {
  const auto made = MakeEnvironment(Registered("mountain_car"));
  ASSERT_FALSE(made);
  EXPECT_THAT(made.error().message(),
              HasSubstr("registered: 'cartpole', 'chain', 'latency', 'python', 'queue'"));
}

TEST(EnvironmentRegistryTest, ARegisteredEnvironmentIsMadeAndConfigured) {
  config::EnvironmentConfig env = Registered("queue", {{"capacity", 5}});
  env.add_initial_omega(1.25);
  auto made = MakeEnvironment(env);
  ASSERT_TRUE(made) << made.error().message();
  EXPECT_EQ((*made)->spec().name, "queue");
  EXPECT_EQ((*made)->configuration()[0], 1.25);
  EXPECT_EQ((*made)->spec().observation_space.high()[0], 5.0);

  env.set_initial_omega(0, 7);
  const auto refused = MakeEnvironment(env);
  ASSERT_FALSE(refused);
  EXPECT_THAT(refused.error().message(),
              HasSubstr("environment.initial_omega"));
}

TEST(EnvironmentRegistryTest, AnEnvironmentWithoutAnExactModelSaysHowToGetOne) {
  const auto model = MakeExactModel(Registered("queue"));
  ASSERT_FALSE(model);
  EXPECT_THAT(model.error().message(),
              HasSubstr("the queue environment has no exact model: fit one"));
  config::EnvironmentConfig chain;
  chain.mutable_chain();
  EXPECT_TRUE(MakeExactModel(chain));
  EXPECT_TRUE(MakeFiniteFamily(chain));
  EXPECT_FALSE(MakeFiniteFamily(Registered("queue")));
}

TEST(EnvironmentRegistryTest, ASecondRegistrationOfANameIsAnError) {
  RegisterEnvironment({.name = "twice", .make = nullptr});
  RegisterEnvironment({.name = "twice", .make = nullptr});
  const auto resolved = ResolveEnvironment(Registered("twice"));
  ASSERT_FALSE(resolved);
  EXPECT_THAT(resolved.error().message(), HasSubstr("registered twice"));
}

}  // namespace
}  // namespace remps
