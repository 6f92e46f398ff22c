#include "learner/runner/memory_estimate.h"

#include <cstdio>
#include <filesystem>
#include <limits>

#include "common/base/memory_limit.h"
#include "common/config/experiment_config.h"

namespace remps {
namespace {

std::string Mebibytes(long double bytes) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.0Lf MiB", bytes / (1024.0L * 1024));
  return buffer;
}

std::string Count(long double n) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, n < 1e7L ? "%.0Lf" : "%.3Lg", n);
  return buffer;
}

int ActionCount(const Space& space) {
  return space.kind() == Space::Kind::kBox ? space.dim() : space.num_values();
}

// θ's size as the registry would make the policy, and the sum of its hidden
// widths (an MLP's activations per sample).
std::pair<long double, long double> PolicySize(
    const config::PolicyConfig& policy, const EnvSpec& spec) {
  const long double state = spec.observation_space.dim();
  switch (policy.kind_case()) {
    case config::PolicyConfig::kLinearSoftmax:
      return {(state + 1) * ActionCount(spec.action_space), 0};
    case config::PolicyConfig::kGaussian: {
      long double parameters = 0, hidden = 0, in = state;
      for (const uint32_t width : policy.gaussian().hidden_units()) {
        parameters += (in + 1) * width;
        hidden += width;
        in = width;
      }
      const long double out = spec.action_space.dim();
      return {parameters + (in + 1) * out + out, hidden};  // + log σ
    }
    default:
      return {state, 0};
  }
}

// Per transition: the set's float columns (s, a, s', r, log μ), done and the
// episode id; as much again for the batches or lanes that fill it; and about
// eight doubles of the learner's own (rewards, weights, log-probabilities).
long double SampleSetBytes(long double budget, const EnvSpec& spec,
                           long double hidden_units) {
  const long double columns =
      4.0L * (2 * spec.observation_space.dim() + spec.action_space.dim() + 2) +
      1 + 8;
  // An MLP's forward and backward passes keep each layer's activations.
  return budget * (2 * columns + 64 + 16 * hidden_units);
}

// A learned model in memory: its weights as read, the refit's gradients and
// Adam moments.
long double ModelBytes(const config::ExperimentConfig& config) {
  const std::string& path = config.model().learned_model_path();
  if (path.empty()) return 0;
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  return error ? 0 : 4.0L * size;
}

}  // namespace

MemoryEstimate EstimateRunMemory(const config::ExperimentConfig& config,
                                 const EnvSpec& spec) {
  MemoryEstimate estimate;
  const auto [parameters, hidden] = PolicySize(config.policy(), spec);
  const long double budget = static_cast<long double>(
      TransitionBudget(config, spec.max_episode_steps));
  const long double threads =
      config.has_sampler_threads() ? config.sampler_threads() : 1;
  estimate.sample_set = SampleSetBytes(budget, spec, hidden);
  estimate.policy_parameters = parameters;
  estimate.policy = parameters * 8.0L * (24 + threads);
  estimate.model = ModelBytes(config);
  return estimate;
}

Status CheckRunFitsInMemory(const config::ExperimentConfig& config,
                            const EnvSpec& spec) {
  const MemoryEstimate estimate = EstimateRunMemory(config, spec);
  const bool configured = config.has_memory_limit_mib();
  const MemoryBound available = MemoryAvailable();
  const long double limit = configured
                                ? config.memory_limit_mib() * 1024.0L * 1024.0L
                                : 0.5L * available.bytes;
  if (estimate.total() <= limit) {
    // Policies index θ with int: no limit makes a larger one possible.
    if (estimate.policy_parameters > std::numeric_limits<int>::max()) {
      return OutOfRangeError("the policy would have " +
                             Count(estimate.policy_parameters) +
                             " parameters; at most 2147483647 are supported");
    }
    return OkStatus();
  }
  const long double budget = static_cast<long double>(
      TransitionBudget(config, spec.max_episode_steps));
  std::string largest;
  if (estimate.sample_set >= estimate.policy &&
      estimate.sample_set >= estimate.model) {
    largest = "a sample set of " + Count(budget) + " transitions, " +
              Mebibytes(estimate.sample_set);
  } else if (estimate.policy >= estimate.model) {
    largest = "a policy of " + Count(estimate.policy_parameters) +
              " parameters, " + Mebibytes(estimate.policy);
  } else {
    largest = "the learned model '" + config.model().learned_model_path() +
              "', " + Mebibytes(estimate.model);
  }
  return OutOfRangeError(
      "this run needs about " + Mebibytes(estimate.total()) + " (most of it " +
      largest + "); the limit is " + Mebibytes(limit) +
      (configured ? " (memory_limit_mib)"
                  : " (half " + available.source +
                        "; set memory_limit_mib to change it)"));
}

}  // namespace remps
