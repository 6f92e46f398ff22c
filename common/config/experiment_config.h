// Loading and validating experiment configs (idl/experiment.proto, text
// format).
//
// Parse errors report "<source>:<line>:<column>: <what>" and name the field
// being read; validation errors name the field by its full path
// ("algorithm.remps.epsilon"). A config that passes ValidateExperimentConfig()
// can be turned into objects without further checks.

#ifndef REMPS_COMMON_CONFIG_EXPERIMENT_CONFIG_H_
#define REMPS_COMMON_CONFIG_EXPERIMENT_CONFIG_H_

#include <cstdint>
#include <filesystem>
#include <string_view>

#include "common/base/status.h"
#include "experiment.pb.h"

namespace remps {

// Parses text-format `text`; `source` names it in messages (a file name).
Result<config::ExperimentConfig> ParseExperimentConfig(std::string_view text,
                                                       std::string_view source);

// The most a config file may hold: a config is a page of text, and a path
// that names something far larger is not one.
inline constexpr uint64_t kMaxConfigFileBytes = 16u << 20;

// Reads and parses a config file, then validates it.
Result<config::ExperimentConfig> LoadExperimentConfig(
    const std::filesystem::path& path);

// Checks that required parts are present and every value is in its domain.
Status ValidateExperimentConfig(const config::ExperimentConfig& config);

// The largest episodes_per_iteration accepted.
inline constexpr uint64_t kMaxEpisodesPerIteration = 100'000;
// The smallest transitions_per_iteration accepted. A handful of transitions
// gives the dual rewards that are almost constant (η = ∞) and the policy
// projection fewer samples than a policy has parameters: θ collapsed (to
// 3.4e-9 with 2, to [283, −13.9, 539, …] with 3 on cart-pole)
// instead of learning. 100 is no recommendation (the shipped configs use
// thousands), only a floor below which no iteration means anything.
inline constexpr uint64_t kMinTransitionsPerIteration = 100;

// The sample set's capacity in transitions: transitions_per_iteration (default
// 10 000), or episodes_per_iteration × max_episode_steps when episodes are
// counted (every episode then fits in full).
uint64_t TransitionBudget(const config::ExperimentConfig& config,
                          int max_episode_steps);

// episodes_per_iteration, or 0 (no limit) when transitions are counted.
uint64_t EpisodeLimit(const config::ExperimentConfig& config);

}  // namespace remps

#endif  // REMPS_COMMON_CONFIG_EXPERIMENT_CONFIG_H_
