#include "common/registry/registry.h"

#include "common/policy/chain_policy.h"
#include "common/policy/gaussian_policy.h"
#include "common/policy/linear_softmax_policy.h"

namespace remps {

Result<std::unique_ptr<ConfMdp>> MakeEnvironment(
    const config::EnvironmentConfig& env) {
  REMPS_ASSIGN_OR_RETURN(const ResolvedEnvironment resolved,
                         ResolveEnvironment(env));
  REMPS_ASSIGN_OR_RETURN(std::unique_ptr<ConfMdp> made,
                         resolved.registration->make(resolved.arguments));
  if (made == nullptr) {
    return FailedPreconditionError("environment '" +
                                   resolved.registration->name +
                                   "': its registration made no environment");
  }
  if (env.initial_omega_size() > 0) {
    const std::vector<double> omega(env.initial_omega().begin(),
                                    env.initial_omega().end());
    const Status configured = made->Configure(omega);
    if (!configured) {
      return std::unexpected(
          configured.error().WithContext("environment.initial_omega"));
    }
  } else {
    REMPS_RETURN_IF_ERROR(
        made->Configure(made->spec().configuration_space.default_value));
  }
  return made;
}

Result<std::unique_ptr<TransitionModel>> MakeExactModel(
    const config::EnvironmentConfig& env) {
  REMPS_ASSIGN_OR_RETURN(const ResolvedEnvironment resolved,
                         ResolveEnvironment(env));
  if (!resolved.registration->make_exact_model) {
    return InvalidArgumentError(
        "the " + resolved.registration->name +
        " environment has no exact model: fit one (remps collect, remps fit) "
        "and set model.learned_model_path");
  }
  return resolved.registration->make_exact_model(resolved.arguments);
}

Result<FiniteCmdpFamily> MakeFiniteFamily(
    const config::EnvironmentConfig& env) {
  REMPS_ASSIGN_OR_RETURN(const ResolvedEnvironment resolved,
                         ResolveEnvironment(env));
  if (!resolved.registration->make_finite_family) {
    return InvalidArgumentError(
        "this algorithm needs a finite CMDP with a known model (the chain); " +
        resolved.registration->name + " has none");
  }
  return resolved.registration->make_finite_family(resolved.arguments);
}

Result<std::unique_ptr<Policy>> MakePolicy(const config::PolicyConfig& policy,
                                           const EnvSpec& spec, uint64_t seed) {
  const int state_dim = spec.observation_space.dim();
  switch (policy.kind_case()) {
    case config::PolicyConfig::kChain: {
      const double theta = policy.chain().has_initial_theta()
                               ? policy.chain().initial_theta()
                               : 0.2;
      REMPS_ASSIGN_OR_RETURN(auto made, ChainPolicy::Create(state_dim, theta));
      return std::unique_ptr<Policy>(std::move(made));
    }
    case config::PolicyConfig::kLinearSoftmax: {
      if (spec.action_space.kind() != Space::Kind::kDiscrete) {
        return InvalidArgumentError(
            "policy.linear_softmax needs discrete actions; " + spec.name +
            " has " + spec.action_space.DebugString());
      }
      REMPS_ASSIGN_OR_RETURN(auto made,
                             LinearSoftmaxPolicy::Create(
                                 state_dim, spec.action_space.num_values()));
      const double scale = policy.linear_softmax().initial_weight_scale();
      if (scale > 0) {
        Rng rng(seed);
        std::vector<double> theta(made->num_params());
        for (double& t : theta) t = scale * rng.Normal();
        REMPS_RETURN_IF_ERROR(made->SetParams(theta));
      }
      return std::unique_ptr<Policy>(std::move(made));
    }
    case config::PolicyConfig::kGaussian: {
      if (spec.action_space.kind() != Space::Kind::kBox) {
        return InvalidArgumentError(
            "policy.gaussian needs continuous actions; " + spec.name + " has " +
            spec.action_space.DebugString());
      }
      const auto& g = policy.gaussian();
      GaussianPolicyOptions options;
      options.hidden_widths.assign(g.hidden_units().begin(),
                                   g.hidden_units().end());
      options.initial_log_std =
          g.has_initial_log_std() ? g.initial_log_std() : 0.0;
      options.initial_weight_scale =
          g.has_initial_weight_scale()
              ? g.initial_weight_scale()
              : (options.hidden_widths.empty() ? 0.0 : 0.1);
      options.init_seed = seed;
      REMPS_ASSIGN_OR_RETURN(
          auto made,
          GaussianPolicy::Create(state_dim, spec.action_space.dim(), options));
      return std::unique_ptr<Policy>(std::move(made));
    }
    case config::PolicyConfig::KIND_NOT_SET:
      break;
  }
  return InvalidArgumentError("policy: no kind set");
}

std::optional<double> ExactAverageReward(const config::EnvironmentConfig& env,
                                         std::span<const double> theta,
                                         std::span<const double> omega) {
  const Result<ResolvedEnvironment> resolved = ResolveEnvironment(env);
  if (!resolved || !resolved->registration->exact_average_reward) {
    return std::nullopt;
  }
  return resolved->registration->exact_average_reward(resolved->arguments,
                                                      theta, omega);
}

}  // namespace remps
