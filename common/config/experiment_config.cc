#include "common/config/experiment_config.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "common/base/closest_name.h"
#include "common/base/file_io.h"
#include "common/environment_registry/environment_registry.h"

namespace remps {
namespace {

using config::ExperimentConfig;

// The identifier of the field whose value starts before `column` on `line`,
// e.g. "epsilon" for "  epsilon: abc" — protobuf's own messages do not always
// name it.
std::string FieldNameBefore(const std::string& line, int column) {
  const size_t colon = line.rfind(':', column > 0 ? column - 1 : 0);
  if (colon == std::string::npos) return "";
  size_t end = colon;
  while (end > 0 && std::isspace(static_cast<unsigned char>(line[end - 1])))
    --end;
  size_t begin = end;
  while (begin > 0 &&
         (std::isalnum(static_cast<unsigned char>(line[begin - 1])) ||
          line[begin - 1] == '_')) {
    --begin;
  }
  return line.substr(begin, end - begin);
}

// "; did you mean 'transitions_per_iteration'?" for protobuf's
// `Message type "remps.config.X" has no field named "y".`, from the fields of
// X; empty for any other message.
std::string FieldSuggestion(const std::string& message) {
  static const std::regex kUnknownField(
      R"re(Message type "([A-Za-z0-9_.]+)" has no field named "([A-Za-z0-9_]+)")re");
  std::smatch match;
  if (!std::regex_search(message, match, kUnknownField)) return "";
  const google::protobuf::Descriptor* type =
      google::protobuf::DescriptorPool::generated_pool()->FindMessageTypeByName(
          match[1].str());
  if (type == nullptr) return "";
  std::vector<std::string> fields;
  for (int i = 0; i < type->field_count(); ++i)
    fields.push_back(type->field(i)->name());
  const auto closest = ClosestName(match[2].str(), fields);
  return closest ? "; did you mean '" + *closest + "'?" : "";
}

class CollectFirstError : public google::protobuf::io::ErrorCollector {
 public:
  CollectFirstError(std::string_view text, std::string_view source)
      : source_(source) {
    std::istringstream in{std::string(text)};
    for (std::string line; std::getline(in, line);) lines_.push_back(line);
  }

  void AddError(int line, int column, const std::string& message) override {
    if (!first_.empty()) return;
    std::string located = source_ + ":" + std::to_string(line + 1) + ":" +
                          std::to_string(column + 1) + ": " + message +
                          FieldSuggestion(message);
    if (line >= 0 && line < static_cast<int>(lines_.size())) {
      const std::string field = FieldNameBefore(lines_[line], column);
      if (!field.empty() &&
          message.find('"' + field + '"') == std::string::npos) {
        located += " (in field '" + field + "')";
      }
    }
    first_ = located;
  }

  const std::string& first() const { return first_; }

 private:
  std::string source_;
  std::vector<std::string> lines_;
  std::string first_;
};

Status RequirePositive(double value, const std::string& path) {
  if (!(std::isfinite(value) && value > 0)) {
    return OutOfRangeError(path + " must be finite and > 0, got " +
                           std::to_string(value));
  }
  return OkStatus();
}

Status RequireNonNegative(double value, const std::string& path) {
  if (!(std::isfinite(value) && value >= 0)) {
    return OutOfRangeError(path + " must be finite and >= 0, got " +
                           std::to_string(value));
  }
  return OkStatus();
}

// The registration of the environment checks its own config
// (common/environment_registry).
Status ValidateEnvironment(const config::EnvironmentConfig& env) {
  REMPS_RETURN_IF_ERROR(ResolveEnvironment(env));
  return OkStatus();
}

Status ValidatePolicyConfig(const config::PolicyConfig& policy) {
  switch (policy.kind_case()) {
    case config::PolicyConfig::kChain:
      if (policy.chain().has_initial_theta() &&
          !(policy.chain().initial_theta() >= 0 &&
            policy.chain().initial_theta() <= 1)) {
        return OutOfRangeError(
            "policy.chain.initial_theta must be in [0, 1], got " +
            std::to_string(policy.chain().initial_theta()));
      }
      return OkStatus();
    case config::PolicyConfig::kLinearSoftmax:
      return RequireNonNegative(policy.linear_softmax().initial_weight_scale(),
                                "policy.linear_softmax.initial_weight_scale");
    case config::PolicyConfig::kGaussian:
      for (int i = 0; i < policy.gaussian().hidden_units_size(); ++i) {
        if (policy.gaussian().hidden_units(i) == 0) {
          return OutOfRangeError("policy.gaussian.hidden_units[" +
                                 std::to_string(i) + "] must be positive");
        }
      }
      return RequireNonNegative(policy.gaussian().initial_weight_scale(),
                                "policy.gaussian.initial_weight_scale");
    case config::PolicyConfig::KIND_NOT_SET:
      return InvalidArgumentError(
          "policy: choose one of 'chain', 'linear_softmax' or 'gaussian'");
  }
  return OkStatus();
}

Status ValidateAlgorithm(const config::AlgorithmConfig& algorithm) {
  switch (algorithm.kind_case()) {
    case config::AlgorithmConfig::kRemps: {
      const auto& remps = algorithm.remps();
      if (remps.has_epsilon()) {
        REMPS_RETURN_IF_ERROR(
            RequirePositive(remps.epsilon(), "algorithm.remps.epsilon"));
      }
      REMPS_RETURN_IF_ERROR(RequireNonNegative(
          remps.dual_regularisation(), "algorithm.remps.dual_regularisation"));
      REMPS_RETURN_IF_ERROR(
          RequireNonNegative(remps.policy_l2(), "algorithm.remps.policy_l2"));
      if (remps.projection() == config::PROJECTION_UNSPECIFIED) {
        return InvalidArgumentError(
            "algorithm.remps.projection is required (PROJECTION_STATIONARY, "
            "PROJECTION_STATE_KERNEL or PROJECTION_DISJOINT)");
      }
      return OkStatus();
    }
    case config::AlgorithmConfig::kGpomdp: {
      const auto& g = algorithm.gpomdp();
      if (g.has_learning_rate()) {
        REMPS_RETURN_IF_ERROR(RequirePositive(
            g.learning_rate(), "algorithm.gpomdp.learning_rate"));
      }
      if (g.has_discount() && !(g.discount() > 0 && g.discount() <= 1)) {
        return OutOfRangeError("algorithm.gpomdp.discount must be in (0, 1]");
      }
      return OkStatus();
    }
    case config::AlgorithmConfig::kReps:
      if (algorithm.reps().has_epsilon()) {
        REMPS_RETURN_IF_ERROR(RequirePositive(algorithm.reps().epsilon(),
                                              "algorithm.reps.epsilon"));
      }
      return OkStatus();
    case config::AlgorithmConfig::kSpmi:
      if (algorithm.spmi().variant() == config::SPMI_UNSPECIFIED) {
        return InvalidArgumentError("algorithm.spmi.variant is required");
      }
      if (algorithm.spmi().has_discount() &&
          !(algorithm.spmi().discount() >= 0 &&
            algorithm.spmi().discount() < 1)) {
        return OutOfRangeError("algorithm.spmi.discount must be in [0, 1)");
      }
      return OkStatus();
    case config::AlgorithmConfig::KIND_NOT_SET:
      return InvalidArgumentError(
          "algorithm: choose one of 'remps', 'gpomdp', 'reps' or 'spmi'");
  }
  return OkStatus();
}

// The online refit's rules: a learned model to refit, an algorithm that uses
// it, and settings in range.
Status ValidateModelRefit(const ExperimentConfig& config) {
  if (!config.model().has_refit()) return OkStatus();
  const auto& refit = config.model().refit();
  if (config.model().learned_model_path().empty()) {
    return InvalidArgumentError(
        "model.refit needs model.learned_model_path: only a learned model is "
        "refitted");
  }
  const auto& algorithm = config.algorithm();
  const bool uses_model =
      algorithm.has_gpomdp() ||
      (algorithm.has_remps() &&
       algorithm.remps().projection() != config::PROJECTION_STATIONARY);
  if (!uses_model) {
    return InvalidArgumentError(
        "model.refit applies to REMPS with the state-kernel or disjoint "
        "projection and to G(PO)MDP, the algorithms that use a learned model");
  }
  // A refit runs through the iteration after the one it follows, so one
  // could not start after every iteration.
  if (refit.has_every() && refit.every() < 2) {
    return OutOfRangeError(
        "model.refit.every must be at least 2 (a refit runs through the "
        "iteration after it starts)");
  }
  if (refit.has_window_transitions() && refit.window_transitions() == 0)
    return OutOfRangeError("model.refit.window_transitions must be positive");
  if (refit.has_batch_size() && refit.batch_size() == 0)
    return OutOfRangeError("model.refit.batch_size must be positive");
  if (refit.has_learning_rate()) {
    REMPS_RETURN_IF_ERROR(
        RequirePositive(refit.learning_rate(), "model.refit.learning_rate"));
  }
  return OkStatus();
}

}  // namespace

Result<ExperimentConfig> ParseExperimentConfig(std::string_view text,
                                               std::string_view source) {
  ExperimentConfig config;
  CollectFirstError errors(text, source);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(std::string(text), &config)) {
    return InvalidArgumentError(errors.first().empty()
                                    ? std::string(source) + ": malformed config"
                                    : errors.first());
  }
  return config;
}

Result<ExperimentConfig> LoadExperimentConfig(
    const std::filesystem::path& path) {
  REMPS_ASSIGN_OR_RETURN(
      const std::string text,
      ReadRegularFile(path, kMaxConfigFileBytes, "config file"));
  REMPS_ASSIGN_OR_RETURN(ExperimentConfig config,
                         ParseExperimentConfig(text, path.string()));
  const Status valid = ValidateExperimentConfig(config);
  if (!valid) return std::unexpected(valid.error().WithContext(path.string()));
  return config;
}

Status ValidateExperimentConfig(const ExperimentConfig& config) {
  if (config.name().empty()) return InvalidArgumentError("name is required");
  // The name becomes a directory under runs/ and part of the run id: it may
  // not leave runs/ or name something else.
  const std::string& name = config.name();
  const bool plain = name.size() <= 100 && name != "." && name != ".." &&
                     std::all_of(name.begin(), name.end(), [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) ||
                              c == '-' || c == '_' || c == '.';
                     });
  if (!plain) {
    return InvalidArgumentError(
        "name must be 1 to 100 letters, digits, '-', '_' or '.' (not '.' or "
        "'..'), got '" +
        name + "'");
  }
  if (!config.has_environment())
    return InvalidArgumentError("environment is required");
  if (!config.has_policy()) return InvalidArgumentError("policy is required");
  if (!config.has_algorithm())
    return InvalidArgumentError("algorithm is required");
  REMPS_RETURN_IF_ERROR(ValidateEnvironment(config.environment()));
  REMPS_RETURN_IF_ERROR(ValidatePolicyConfig(config.policy()));
  REMPS_RETURN_IF_ERROR(ValidateAlgorithm(config.algorithm()));
  REMPS_RETURN_IF_ERROR(ValidateModelRefit(config));
  for (int i = 0; i < config.environment().initial_omega_size(); ++i) {
    if (!std::isfinite(config.environment().initial_omega(i))) {
      return InvalidArgumentError("environment.initial_omega[" +
                                  std::to_string(i) + "] is not finite");
    }
  }
  if (config.has_transitions_per_iteration() &&
      config.transitions_per_iteration() < kMinTransitionsPerIteration) {
    return OutOfRangeError(
        "transitions_per_iteration must be at least " +
        std::to_string(kMinTransitionsPerIteration) + ", got " +
        std::to_string(config.transitions_per_iteration()) +
        " (fewer give the dual nearly constant rewards and the policy "
        "projection too few samples: θ collapses instead of learning)");
  }
  if (config.has_episodes_per_iteration()) {
    if (config.has_transitions_per_iteration()) {
      return InvalidArgumentError(
          "set transitions_per_iteration or episodes_per_iteration, not both");
    }
    if (config.episodes_per_iteration() == 0 ||
        config.episodes_per_iteration() > kMaxEpisodesPerIteration) {
      return OutOfRangeError("episodes_per_iteration must be in [1, " +
                             std::to_string(kMaxEpisodesPerIteration) +
                             "], got " +
                             std::to_string(config.episodes_per_iteration()));
    }
  }
  if (config.has_iterations() && config.iterations() == 0) {
    return OutOfRangeError("iterations must be positive");
  }
  for (int i = 0; i < config.configurator().max_change_size(); ++i) {
    if (std::isnan(config.configurator().max_change(i))) {
      return InvalidArgumentError("configurator.max_change[" +
                                  std::to_string(i) + "] is not a number");
    }
  }
  if (config.has_sampler_threads() &&
      (config.sampler_threads() == 0 || config.sampler_threads() > 1024)) {
    return OutOfRangeError("sampler_threads must be in [1, 1024], got " +
                           std::to_string(config.sampler_threads()));
  }
  return OkStatus();
}

uint64_t TransitionBudget(const config::ExperimentConfig& config,
                          int max_episode_steps) {
  if (config.has_episodes_per_iteration()) {
    return config.episodes_per_iteration() *
           static_cast<uint64_t>(std::max(max_episode_steps, 1));
  }
  return config.has_transitions_per_iteration()
             ? config.transitions_per_iteration()
             : 10'000;
}

uint64_t EpisodeLimit(const config::ExperimentConfig& config) {
  return config.has_episodes_per_iteration() ? config.episodes_per_iteration()
                                             : 0;
}

}  // namespace remps
