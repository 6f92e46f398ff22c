#include "deploy/cli/sweep_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/base/number_list.h"
#include "common/cli/command_line.h"
#include "common/registry/registry.h"
#include "common/rollout/rollout.h"
#include "deploy/cli/aggregate.h"
#include "learner/runner/checkpoint_io.h"

namespace remps {
namespace {

// "1,2;3,4" → {{1, 2}, {3, 4}}: configurations separated by ';', coordinates
// by ','. A one-dimensional sweep may list values with ',' alone.
Result<std::vector<std::vector<double>>> ParseOmegas(const std::string& text,
                                                     int dim) {
  std::vector<std::vector<double>> omegas;
  std::stringstream groups(text);
  for (std::string group; std::getline(groups, group, ';');) {
    auto omega = ParseNumberList(group);
    if (!omega) {
      return InvalidArgumentError("--omega: " + omega.error().message());
    }
    if (dim == 1) {
      for (double v : *omega) omegas.push_back({v});
    } else {
      omegas.push_back(std::move(*omega));
    }
  }
  if (omegas.empty())
    return InvalidArgumentError("--omega lists no configuration");
  for (const auto& omega : omegas) {
    if (static_cast<int>(omega.size()) != dim) {
      return InvalidArgumentError("--omega: each configuration needs " +
                                  std::to_string(dim) +
                                  " values (separate configurations with ';')");
    }
  }
  return omegas;
}

}  // namespace

Result<std::vector<SweepRow>> SweepConfigurations(
    const config::ExperimentConfig& config, std::span<const double> theta,
    const std::vector<std::vector<double>>& omegas, size_t episodes,
    uint64_t seed) {
  REMPS_ASSIGN_OR_RETURN(auto env, MakeEnvironment(config.environment()));
  const EnvSpec spec = env->spec();
  REMPS_ASSIGN_OR_RETURN(auto policy, MakePolicy(config.policy(), spec, 1));
  REMPS_RETURN_IF_ERROR(policy->SetParams(theta));
  REMPS_ASSIGN_OR_RETURN(
      RolloutWorker worker,
      RolloutWorker::Create(std::move(env), std::move(policy)));
  TransitionBatch episode(
      spec.observation_space.dim(), spec.action_space.dim(),
      static_cast<size_t>(std::max(spec.max_episode_steps, 1)));
  std::vector<SweepRow> rows;
  for (const auto& omega : omegas) {
    REMPS_RETURN_IF_ERROR(worker.env().Configure(omega));
    double sum = 0, square_sum = 0, length_sum = 0;
    for (size_t e = 0; e < episodes; ++e) {
      episode.Clear();
      REMPS_ASSIGN_OR_RETURN(
          const EpisodeResult result,
          worker.RunEpisode(EpisodeSeed(seed, e), e, episode));
      sum += result.total_reward;
      square_sum += result.total_reward * result.total_reward;
      length_sum += static_cast<double>(result.steps);
    }
    const double n = static_cast<double>(episodes);
    const double mean = sum / n;
    const double variance =
        episodes > 1 ? std::max(0.0, (square_sum - n * mean * mean) / (n - 1))
                     : 0;
    rows.push_back({.omega = omega,
                    .episodes = episodes,
                    .return_mean = mean,
                    .return_ci95 = episodes > 1 ? StudentT95(episodes - 1) *
                                                      std::sqrt(variance / n)
                                                : 0,
                    .length_mean = length_sum / n});
  }
  return rows;
}

int SweepCommand(const std::vector<std::string>& args) {
  CLI::App app(
      "The return of a run's final policy under other "
      "configurations (CSV).",
      "remps sweep");
  ConfigureApp(app);
  std::string run_dir, omega_text;
  uint64_t episodes = 500, seed = 1;
  app.add_option("RUN_DIR", run_dir, "a run directory with checkpoint.pb")
      ->required();
  app.add_option("--omega", omega_text,
                 "configurations W1,W2,... (one value each, or ';'-separated "
                 "vectors)")
      ->required();
  app.add_option("--episodes", episodes, "episodes per configuration")
      ->check(CLI::Range(uint64_t{1}, uint64_t{10'000'000}));
  app.add_option("--seed", seed, "seed of the evaluation");
  if (const auto exit = Parse(app, args)) return *exit;
  const auto checkpoint =
      ReadCheckpoint(std::filesystem::path(run_dir) / "checkpoint.pb");
  if (!checkpoint) {
    std::fprintf(stderr, "remps sweep: %s\n",
                 checkpoint.error().message().c_str());
    return 2;
  }
  const auto omegas = ParseOmegas(omega_text, checkpoint->omega_size());
  if (!omegas) {
    std::fprintf(stderr, "remps sweep: %s\n", omegas.error().message().c_str());
    return 2;
  }
  const std::vector<double> theta(checkpoint->theta().begin(),
                                  checkpoint->theta().end());
  const auto rows =
      SweepConfigurations(checkpoint->config(), theta, *omegas, episodes, seed);
  if (!rows) {
    std::fprintf(stderr, "remps sweep: %s\n", rows.error().message().c_str());
    return 2;
  }
  for (int k = 0; k < checkpoint->omega_size(); ++k)
    std::printf("omega_%d,", k);
  std::printf("episodes,return_mean,return_ci95,length_mean\n");
  for (const SweepRow& row : *rows) {
    for (double w : row.omega) std::printf("%.6g,", w);
    std::printf("%zu,%.4f,%.4f,%.3f\n", row.episodes, row.return_mean,
                row.return_ci95, row.length_mean);
  }
  return 0;
}

}  // namespace remps
