// `remps demo`: simulates the chain and the cart-pole under their thesis start
// parameters and reports sample statistics next to the exact average reward
// where it is known. It exercises the whole CMDP library (environments,
// policies, rollout, exact tools) in a few seconds.

#ifndef REMPS_DEPLOY_CLI_DEMO_H_
#define REMPS_DEPLOY_CLI_DEMO_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct DemoOptions {
  uint64_t transitions = 100'000;  // per environment
  uint64_t seed = 1;
  bool help_shown = false;  // --help or --version: nothing to run
};

struct DemoStats {
  std::string environment;
  std::vector<double> theta_head;  // the first policy parameters (at most 4)
  std::vector<double> omega;
  uint64_t transitions = 0;
  uint64_t episodes_finished = 0;
  double mean_return = 0;  // over finished episodes
  double mean_episode_length = 0;
  double mean_reward = 0;  // per transition
  double reward_standard_error = 0;
  std::optional<double> exact_average_reward;
  double seconds = 0;
};

// Parses the demo's flags: --transitions N, --seed S.
Result<DemoOptions> ParseDemoOptions(const std::vector<std::string>& args);

// Runs the demonstration on the chain and the cart-pole.
Result<std::vector<DemoStats>> RunDemo(const DemoOptions& options);

// One human-readable line per report.
std::string FormatDemoStats(const DemoStats& report);

// `remps demo ARGS`; the process exit status.
int DemoCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_DEMO_H_
