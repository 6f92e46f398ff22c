#include "learner/runner/algorithm_factory.h"

#include "common/model/chain_model.h"
#include "common/model/gaussian_mlp_model.h"
#include "common/registry/registry.h"
#include "learner/baselines/gpomdp.h"
#include "learner/baselines/spmi.h"
#include "learner/remps/exact_remps.h"
#include "learner/remps/remps_algorithm.h"

namespace remps {
namespace {}  // namespace

Result<GaussianMlpModel> LoadLearnedModel(
    const config::ExperimentConfig& config, const EnvSpec& spec) {
  const std::string& path = config.model().learned_model_path();
  REMPS_ASSIGN_OR_RETURN(GaussianMlpModel model, GaussianMlpModel::Load(path));
  const int state_dim = spec.observation_space.dim();
  const int action_dim = spec.action_space.dim();
  const int configuration_dim = spec.configuration_space.dim();
  if (model.state_dim() != state_dim || model.action_dim() != action_dim ||
      model.configuration_dim() != configuration_dim) {
    return InvalidArgumentError(
        "model.learned_model_path: " + path + " models " +
        std::to_string(model.state_dim()) + "/" +
        std::to_string(model.action_dim()) + "/" +
        std::to_string(model.configuration_dim()) +
        " state/action/configuration dims, the environment has " +
        std::to_string(state_dim) + "/" + std::to_string(action_dim) + "/" +
        std::to_string(configuration_dim));
  }
  return model;
}

namespace {

// The model an algorithm projects with: `learned` (a run's refitted model)
// when given, else the one of model.learned_model_path, the chain's
// mis-specified variant, or the environment's exact model.
Result<std::shared_ptr<const TransitionModel>> ProjectionModel(
    const config::ExperimentConfig& config, const EnvSpec& spec,
    bool mis_specified, std::shared_ptr<const TransitionModel> learned) {
  const auto& env = config.environment();
  if (mis_specified) {
    if (env.kind_case() != config::EnvironmentConfig::kChain ||
        env.chain().k_only_in_s1()) {
      return InvalidArgumentError(
          "algorithm.remps.mis_specified_chain_model applies only to the "
          "default chain "
          "(it projects with the 'k only in s1' variant)");
    }
    ChainParams variant = ToChainParams(env.chain());
    variant.k_only_in_s1 = true;
    return std::shared_ptr<const TransitionModel>(
        new ChainTransitionModel(variant));
  }
  if (!config.model().learned_model_path().empty()) {
    if (mis_specified) {
      return InvalidArgumentError(
          "algorithm.remps.mis_specified_chain_model and "
          "model.learned_model_path exclude each other");
    }
    if (learned) return learned;
    REMPS_ASSIGN_OR_RETURN(GaussianMlpModel model,
                           LoadLearnedModel(config, spec));
    return std::shared_ptr<const TransitionModel>(
        std::make_shared<GaussianMlpModel>(std::move(model)));
  }
  REMPS_ASSIGN_OR_RETURN(auto model, MakeExactModel(env));
  return std::shared_ptr<const TransitionModel>(std::move(model));
}

Result<Projection> ToProjection(config::ProjectionKind kind) {
  switch (kind) {
    case config::PROJECTION_STATIONARY:
      return Projection::kStationary;
    case config::PROJECTION_STATE_KERNEL:
      return Projection::kStateKernel;
    case config::PROJECTION_DISJOINT:
      return Projection::kDisjoint;
    default:
      return InvalidArgumentError("algorithm.remps.projection is not set");
  }
}

Result<SpmiVariant> ToSpmiVariant(config::SpmiVariant variant) {
  switch (variant) {
    case config::SPMI:
      return SpmiVariant::kSpmi;
    case config::SPMI_ALT:
      return SpmiVariant::kSpmiAlt;
    case config::SPMI_SUP:
      return SpmiVariant::kSpmiSup;
    case config::SPI_SMI:
      return SpmiVariant::kSpiSmi;
    case config::SMI_SPI:
      return SpmiVariant::kSmiSpi;
    default:
      return InvalidArgumentError("algorithm.spmi.variant is not set");
  }
}

int Threads(const config::ExperimentConfig& config) {
  return config.has_sampler_threads()
             ? static_cast<int>(config.sampler_threads())
             : 1;
}

using MadeAlgorithm = Result<std::unique_ptr<Algorithm>>;

// The adaptive KL bound a config asks for (`present`: it has the message),
// its defaults relative to the configured ε; none when it asks for none.
Result<std::optional<AdaptiveEpsilonOptions>> AdaptiveBound(
    bool present, const config::AdaptiveEpsilonConfig& c, double epsilon) {
  if (!present) return std::nullopt;
  const AdaptiveEpsilonOptions options{
      .min = c.has_min() ? c.min() : epsilon / 10,
      .max = c.has_max() ? c.max() : epsilon * 10,
      .shrink = c.has_shrink() ? c.shrink() : 0.5,
      .grow = c.has_grow() ? c.grow() : 1.5,
      .low_ratio = c.has_low_ratio() ? c.low_ratio() : 0.25,
      .high_ratio = c.has_high_ratio() ? c.high_ratio() : 0.75,
      .projected_prediction =
          c.prediction() == config::ADAPTIVE_PREDICTION_PROJECTED};
  REMPS_RETURN_IF_ERROR(ValidateAdaptiveEpsilon(options));
  return options;
}

MadeAlgorithm MakeExactRemps(const config::ExperimentConfig& config,
                             const EnvSpec& spec, const Policy& policy,
                             std::shared_ptr<const TransitionModel> model) {
  const auto& r = config.algorithm().remps();
  REMPS_ASSIGN_OR_RETURN(FiniteCmdpFamily family,
                         MakeFiniteFamily(config.environment()));
  return std::unique_ptr<Algorithm>(new ExactRempsAlgorithm(
      {.epsilon = r.has_epsilon() ? r.epsilon() : 1e-3,
       .policy_l2 = r.policy_l2()},
      policy.Clone(), std::move(model), std::move(family), spec));
}

MadeAlgorithm MakeRemps(const config::ExperimentConfig& config,
                        const EnvSpec& spec, const Policy& policy,
                        std::shared_ptr<const TransitionModel> learned) {
  const auto& r = config.algorithm().remps();
  REMPS_ASSIGN_OR_RETURN(
      auto model, ProjectionModel(config, spec, r.mis_specified_chain_model(),
                                  std::move(learned)));
  REMPS_ASSIGN_OR_RETURN(const Projection projection,
                         ToProjection(r.projection()));
  if (r.exact()) {
    if (r.has_adaptive_epsilon()) {
      return InvalidArgumentError(
          "algorithm.remps.adaptive_epsilon is for sample-based REMPS, not "
          "algorithm.remps.exact");
    }
    if (projection != Projection::kStationary ||
        r.mis_specified_chain_model()) {
      return InvalidArgumentError(
          "algorithm.remps.exact needs projection PROJECTION_STATIONARY and "
          "the consistent model");
    }
    return MakeExactRemps(config, spec, policy, std::move(model));
  }
  if (r.configuration_bias_correction() &&
      projection != Projection::kDisjoint) {
    return InvalidArgumentError(
        "algorithm.remps.configuration_bias_correction needs projection "
        "PROJECTION_DISJOINT");
  }
  const double epsilon = r.has_epsilon() ? r.epsilon() : 1e-3;
  REMPS_ASSIGN_OR_RETURN(
      auto adaptive,
      AdaptiveBound(r.has_adaptive_epsilon(), r.adaptive_epsilon(), epsilon));
  const RempsOptions options{
      .epsilon = epsilon,
      .dual_regularisation = r.dual_regularisation(),
      .projection = projection,
      .policy_l2 = r.policy_l2(),
      .configuration_bias_correction = r.configuration_bias_correction(),
      .num_threads = Threads(config),
      .adaptive_epsilon = adaptive};
  return std::unique_ptr<Algorithm>(
      new RempsAlgorithm(options, policy.Clone(), std::move(model), spec));
}

MadeAlgorithm MakeReps(const config::ExperimentConfig& config,
                       const EnvSpec& spec, const Policy& policy,
                       std::shared_ptr<const TransitionModel> learned) {
  const auto& r = config.algorithm().reps();
  // REPS projects the policy alone and needs no model: an environment
  // without an exact one (the racing task) runs it without.
  std::shared_ptr<const TransitionModel> model;
  if (auto made = ProjectionModel(config, spec, false, std::move(learned))) {
    model = std::move(*made);
  } else if (!config.model().learned_model_path().empty()) {
    return std::unexpected(made.error());
  }
  const double epsilon = r.has_epsilon() ? r.epsilon() : 1e-3;
  REMPS_ASSIGN_OR_RETURN(
      auto adaptive,
      AdaptiveBound(r.has_adaptive_epsilon(), r.adaptive_epsilon(), epsilon));
  const RempsOptions options{.epsilon = epsilon,
                             .projection = Projection::kPolicyOnly,
                             .policy_l2 = r.policy_l2(),
                             .num_threads = Threads(config),
                             .adaptive_epsilon = adaptive};
  return std::unique_ptr<Algorithm>(
      new RempsAlgorithm(options, policy.Clone(), std::move(model), spec));
}

MadeAlgorithm MakeGpomdp(const config::ExperimentConfig& config,
                         const EnvSpec& spec, const Policy& policy,
                         std::shared_ptr<const TransitionModel> learned) {
  const auto& g = config.algorithm().gpomdp();
  REMPS_ASSIGN_OR_RETURN(
      auto model, ProjectionModel(config, spec, false, std::move(learned)));
  const GpomdpOptions options{
      .learning_rate = g.has_learning_rate() ? g.learning_rate() : 1e-2,
      .discount = g.has_discount() ? g.discount() : 1.0,
      .standardise_rewards =
          g.has_standardise_rewards() ? g.standardise_rewards() : true,
      .scale_rewards_only = g.scale_rewards_only(),
      .reinforce = g.reinforce()};
  return std::unique_ptr<Algorithm>(
      new GpomdpAlgorithm(options, policy.Clone(), std::move(model), spec));
}

MadeAlgorithm MakeSpmi(const config::ExperimentConfig& config,
                       const EnvSpec& spec, const Policy& policy) {
  const auto& sp = config.algorithm().spmi();
  REMPS_ASSIGN_OR_RETURN(const SpmiVariant variant,
                         ToSpmiVariant(sp.variant()));
  REMPS_ASSIGN_OR_RETURN(FiniteCmdpFamily family,
                         MakeFiniteFamily(config.environment()));
  REMPS_ASSIGN_OR_RETURN(
      auto made, SpmiAlgorithm::Create(
                     {.variant = variant,
                      .discount = sp.has_discount() ? sp.discount() : 0.99},
                     policy.Clone(), std::move(family), spec));
  return std::unique_ptr<Algorithm>(std::move(made));
}

}  // namespace

Result<std::unique_ptr<Algorithm>> MakeAlgorithm(
    const config::ExperimentConfig& config, const EnvSpec& spec,
    const Policy& policy, std::shared_ptr<const TransitionModel> learned) {
  switch (config.algorithm().kind_case()) {
    case config::AlgorithmConfig::kRemps:
      return MakeRemps(config, spec, policy, std::move(learned));
    case config::AlgorithmConfig::kReps:
      return MakeReps(config, spec, policy, std::move(learned));
    case config::AlgorithmConfig::kGpomdp:
      return MakeGpomdp(config, spec, policy, std::move(learned));
    case config::AlgorithmConfig::kSpmi:
      return MakeSpmi(config, spec, policy);
    case config::AlgorithmConfig::KIND_NOT_SET:
      break;
  }
  return InvalidArgumentError("algorithm: no kind set");
}

}  // namespace remps
