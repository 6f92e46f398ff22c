// `remps sweep RUN_DIR --omega W1,W2,... [--episodes N] [--seed S]`: how the
// policy a run ended with (RUN_DIR/checkpoint.pb) performs under other
// configurations — the question behind every "is the configuration the learner
// chose a good one?". For each ω, N whole episodes (default 500) are simulated
// in-process; the output is CSV on stdout:
//   omega_0[,omega_1…],episodes,return_mean,return_ci95,length_mean
// with return_ci95 the half-width of the 95% confidence interval of the mean.
// Episode seeds depend on S (default 1) and the episode index only, so every ω
// sees the same noise stream (common random numbers).

#ifndef REMPS_DEPLOY_CLI_SWEEP_COMMAND_H_
#define REMPS_DEPLOY_CLI_SWEEP_COMMAND_H_

#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "experiment.pb.h"

namespace remps {

struct SweepRow {
  std::vector<double> omega;
  size_t episodes = 0;
  double return_mean = 0, return_ci95 = 0, length_mean = 0;
};

// Simulates `episodes` episodes of the config's environment under each of
// `omegas` with the policy at `theta`. Fails on a θ or an ω the environment
// rejects, naming it.
Result<std::vector<SweepRow>> SweepConfigurations(
    const config::ExperimentConfig& config, std::span<const double> theta,
    const std::vector<std::vector<double>>& omegas, size_t episodes,
    uint64_t seed);

int SweepCommand(const std::vector<std::string>& args);

}  // namespace remps

#endif  // REMPS_DEPLOY_CLI_SWEEP_COMMAND_H_
