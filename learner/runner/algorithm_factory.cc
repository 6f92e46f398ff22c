#include "learner/runner/algorithm_factory.h"

#include "common/model/chain_model.h"
#include "common/registry/registry.h"
#include "learner/baselines/gpomdp.h"
#include "learner/remps/remps_algorithm.h"

namespace remps {
namespace {

Result<std::shared_ptr<const TransitionModel>> ProjectionModel(
    const config::ExperimentConfig& config, bool mis_specified) {
  const auto& env = config.environment();
  if (mis_specified) {
    if (env.kind_case() != config::EnvironmentConfig::kChain || env.chain().k_only_in_s1()) {
      return InvalidArgumentError(
          "algorithm.remps.mis_specified_chain_model applies only to the default chain "
          "(it projects with the 'k only in s1' variant)");
    }
    ChainParams variant = ToChainParams(env.chain());
    variant.k_only_in_s1 = true;
    return std::shared_ptr<const TransitionModel>(new ChainTransitionModel(variant));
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

int Threads(const config::ExperimentConfig& config) {
  return config.has_sampler_threads() ? static_cast<int>(config.sampler_threads()) : 1;
}

}  // namespace

Result<std::unique_ptr<Algorithm>> MakeAlgorithm(const config::ExperimentConfig& config,
                                                 const EnvSpec& spec, const Policy& policy) {
  const auto& algorithm = config.algorithm();
  switch (algorithm.kind_case()) {
    case config::AlgorithmConfig::kRemps: {
      const auto& r = algorithm.remps();
      REMPS_ASSIGN_OR_RETURN(auto model, ProjectionModel(config, r.mis_specified_chain_model()));
      REMPS_ASSIGN_OR_RETURN(const Projection projection, ToProjection(r.projection()));
      RempsOptions options{.epsilon = r.has_epsilon() ? r.epsilon() : 1e-3,
                           .dual_regularisation = r.dual_regularisation(),
                           .projection = projection,
                           .policy_l2 = r.policy_l2(),
                           .num_threads = Threads(config)};
      return std::unique_ptr<Algorithm>(
          new RempsAlgorithm(options, policy.Clone(), std::move(model), spec));
    }
    case config::AlgorithmConfig::kReps: {
      const auto& r = algorithm.reps();
      REMPS_ASSIGN_OR_RETURN(auto model, ProjectionModel(config, false));
      RempsOptions options{.epsilon = r.has_epsilon() ? r.epsilon() : 1e-3,
                           .projection = Projection::kPolicyOnly,
                           .policy_l2 = r.policy_l2(),
                           .num_threads = Threads(config)};
      return std::unique_ptr<Algorithm>(
          new RempsAlgorithm(options, policy.Clone(), std::move(model), spec));
    }
    case config::AlgorithmConfig::kGpomdp: {
      const auto& g = algorithm.gpomdp();
      REMPS_ASSIGN_OR_RETURN(auto model, ProjectionModel(config, false));
      GpomdpOptions options{.learning_rate = g.has_learning_rate() ? g.learning_rate() : 1e-2,
                            .discount = g.has_discount() ? g.discount() : 1.0,
                            .standardise_rewards =
                                g.has_standardise_rewards() ? g.standardise_rewards() : true,
                            .reinforce = g.reinforce()};
      return std::unique_ptr<Algorithm>(
          new GpomdpAlgorithm(options, policy.Clone(), std::move(model), spec));
    }
    case config::AlgorithmConfig::kSpmi:
      return InvalidArgumentError("algorithm.spmi is not available yet");
    case config::AlgorithmConfig::KIND_NOT_SET:
      break;
  }
  return InvalidArgumentError("algorithm: no kind set");
}

}  // namespace remps
