#include "deploy/cli/demo.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/cli/command_line.h"
#include "common/config/experiment_config.h"
#include "common/registry/registry.h"
#include "common/rollout/rollout.h"

namespace remps {
namespace {

constexpr char kChainDemo[] = R"pb(
  name: "demo-chain"
  environment {
    chain {}
    initial_omega: 0.8
  }
  policy { chain { initial_theta: 0.2 } }
  algorithm { remps { projection: PROJECTION_STATIONARY } }
)pb";

constexpr char kCartPoleDemo[] = R"pb(
  name: "demo-cartpole"
  environment {
    cartpole {}
    initial_omega: 8
  }
  policy { linear_softmax {} }
  algorithm { remps { projection: PROJECTION_STATE_KERNEL } }
)pb";

Result<DemoStats> RunOne(const char* text, const DemoOptions& options) {
  REMPS_ASSIGN_OR_RETURN(const config::ExperimentConfig config,
                         ParseExperimentConfig(text, "built-in demo"));
  REMPS_RETURN_IF_ERROR(ValidateExperimentConfig(config));
  REMPS_ASSIGN_OR_RETURN(auto env, MakeEnvironment(config.environment()));
  REMPS_ASSIGN_OR_RETURN(
      auto policy, MakePolicy(config.policy(), env->spec(), options.seed));
  DemoStats report;
  report.environment = env->spec().name;
  const auto theta = policy->params();
  report.theta_head.assign(theta.begin(),
                           theta.begin() + std::min<size_t>(4, theta.size()));
  const auto omega = env->configuration();
  report.omega.assign(omega.begin(), omega.end());
  report.exact_average_reward =
      ExactAverageReward(config.environment(), theta, omega);

  const int state_dim = env->spec().observation_space.dim();
  const int action_dim = env->spec().action_space.dim();
  REMPS_ASSIGN_OR_RETURN(
      RolloutWorker worker,
      RolloutWorker::Create(std::move(env), std::move(policy)));
  TransitionBatch batch(state_dim, action_dim, options.transitions);
  const auto start = std::chrono::steady_clock::now();
  REMPS_ASSIGN_OR_RETURN(const RolloutStats stats,
                         worker.FillBatch(options.seed, 0, batch));
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();

  report.transitions = stats.transitions;
  report.episodes_finished = stats.episodes_finished;
  if (stats.episodes_finished > 0) {
    report.mean_return = stats.finished_return_sum / stats.episodes_finished;
    report.mean_episode_length =
        static_cast<double>(stats.finished_length_sum) /
        stats.episodes_finished;
  }
  report.mean_reward = stats.reward_sum / stats.transitions;
  double sum_sq = 0;
  for (size_t i = 0; i < batch.size(); ++i) {
    const double d = batch.reward(i) - report.mean_reward;
    sum_sq += d * d;
  }
  // Naive i.i.d. standard error: transitions within an episode are correlated,
  // so the true uncertainty of the chain's mean reward is somewhat larger.
  report.reward_standard_error =
      std::sqrt(sum_sq / (batch.size() - 1) / batch.size());
  return report;
}

std::string Join(const std::vector<double>& values) {
  std::string out;
  char buffer[32];
  for (size_t i = 0; i < values.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%.4g", i ? ", " : "", values[i]);
    out += buffer;
  }
  return out;
}

}  // namespace

Result<DemoOptions> ParseDemoOptions(const std::vector<std::string>& args) {
  CLI::App app(
      "Simulates the chain and the cart-pole at their thesis start "
      "parameters.",
      "remps demo");
  ConfigureApp(app);
  DemoOptions options;
  app.add_option("--transitions", options.transitions,
                 "transitions per environment")
      ->check(CLI::Range(uint64_t{2}, uint64_t{100'000'000}));
  app.add_option("--seed", options.seed, "seed of the simulations");
  REMPS_ASSIGN_OR_RETURN(const bool go_on, ParseArgs(app, args));
  options.help_shown = !go_on;
  return options;
}

Result<std::vector<DemoStats>> RunDemo(const DemoOptions& options) {
  std::vector<DemoStats> reports;
  for (const char* text : {kChainDemo, kCartPoleDemo}) {
    REMPS_ASSIGN_OR_RETURN(DemoStats report, RunOne(text, options));
    reports.push_back(std::move(report));
  }
  return reports;
}

std::string FormatDemoStats(const DemoStats& r) {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "%-9s theta=[%s] omega=[%s]  %llu transitions, %llu episodes, "
      "return %.2f, length %.1f, reward/step %.4f ± %.4f",
      r.environment.c_str(), Join(r.theta_head).c_str(), Join(r.omega).c_str(),
      static_cast<unsigned long long>(r.transitions),
      static_cast<unsigned long long>(r.episodes_finished), r.mean_return,
      r.mean_episode_length, r.mean_reward, r.reward_standard_error);
  std::string out = line;
  if (r.exact_average_reward) {
    std::snprintf(line, sizeof line, ", exact J %.4f", *r.exact_average_reward);
    out += line;
  } else {
    out += ", exact J unknown";
  }
  std::snprintf(line, sizeof line, "  (%.2f M transitions/s)",
                r.transitions / r.seconds / 1e6);
  return out + line;
}

int DemoCommand(const std::vector<std::string>& args) {
  const auto options = ParseDemoOptions(args);
  if (!options) {
    std::fprintf(stderr, "remps demo: %s\n", options.error().message().c_str());
    return kExitUsage;
  }
  if (options->help_shown) return kExitOk;
  std::printf("remps demo: %llu transitions per environment, seed %llu\n",
              static_cast<unsigned long long>(options->transitions),
              static_cast<unsigned long long>(options->seed));
  const auto reports = RunDemo(*options);
  if (!reports) {
    std::fprintf(stderr, "remps demo: %s\n",
                 reports.error().message().c_str());
    return kExitFailure;
  }
  for (const auto& report : *reports)
    std::printf("%s\n", FormatDemoStats(report).c_str());
  return kExitOk;
}

}  // namespace remps
