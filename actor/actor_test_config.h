// For the actor's tests: the chain config they run (θ = 0.2, ω = 0.8, seed 5,
// REMPS), under the experiment name `name`.
#ifndef REMPS_ACTOR_ACTOR_TEST_CONFIG_H_
#define REMPS_ACTOR_ACTOR_TEST_CONFIG_H_

#include <gtest/gtest.h>

#include <string>

#include "common/config/experiment_config.h"

namespace remps {

inline config::ExperimentConfig ChainTestConfig(const std::string& name) {
  auto config =
      ParseExperimentConfig("name: \"" + name +
                                "\"\n"
                                "environment { chain {} initial_omega: 0.8 }\n"
                                "policy { chain { initial_theta: 0.2 } }\n"
                                "algorithm { remps {} }\n"
                                "seed: 5\n",
                            "test");
  EXPECT_TRUE(config.has_value());
  return *config;
}

}  // namespace remps

#endif  // REMPS_ACTOR_ACTOR_TEST_CONFIG_H_
