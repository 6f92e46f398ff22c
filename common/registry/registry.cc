#include "common/registry/registry.h"

#include "common/model/cartpole_model.h"
#include "common/model/chain_model.h"
#include "common/policy/chain_policy.h"
#include "common/policy/gaussian_policy.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/racing/racing_cmdp.h"
#include "common/scr/scr_environment.h"

namespace remps {

ChainParams ToChainParams(const config::ChainConfig& chain) {
  ChainParams params;
  if (chain.has_slip_ratio_k()) params.slip_ratio_k = chain.slip_ratio_k();
  if (chain.has_episode_length()) {
    params.episode_length = static_cast<int>(chain.episode_length());
  }
  params.k_only_in_s1 = chain.k_only_in_s1();
  return params;
}

CartPoleParams ToCartPoleParams(const config::CartPoleConfig& cartpole) {
  CartPoleParams params;
  if (cartpole.has_action_noise_std()) {
    params.action_noise_std = cartpole.action_noise_std();
  }
  if (cartpole.has_state_noise_std())
    params.state_noise_std = cartpole.state_noise_std();
  if (cartpole.has_max_steps())
    params.max_steps = static_cast<int>(cartpole.max_steps());
  return params;
}

ScrOptions ToScrOptions(const config::ScrConfig& scr) {
  ScrOptions options;
  if (!scr.host().empty()) options.host = scr.host();
  if (scr.has_port()) options.port = static_cast<uint16_t>(scr.port());
  if (scr.has_timeout_ms())
    options.timeout = std::chrono::milliseconds(scr.timeout_ms());
  if (scr.has_max_steps())
    options.max_steps = static_cast<int>(scr.max_steps());
  if (!scr.client_id().empty()) options.client_id = scr.client_id();
  return options;
}

Result<std::unique_ptr<ConfMdp>> MakeEnvironment(
    const config::EnvironmentConfig& env) {
  std::unique_ptr<ConfMdp> made;
  switch (env.kind_case()) {
    case config::EnvironmentConfig::kChain: {
      REMPS_ASSIGN_OR_RETURN(made,
                             ChainCmdp::Create(ToChainParams(env.chain())));
      break;
    }
    case config::EnvironmentConfig::kCartpole: {
      REMPS_ASSIGN_OR_RETURN(
          made, CartPoleCmdp::Create(ToCartPoleParams(env.cartpole())));
      break;
    }
    case config::EnvironmentConfig::kRacing: {
      const auto& racing = env.racing();
      const std::string name =
          racing.track().empty() ? "technical" : racing.track();
      Result<Track> track = LoadTrack(name);
      if (!track) {
        return std::unexpected(
            track.error().WithContext("environment.racing.track"));
      }
      RacingParams params;
      if (racing.has_max_steps())
        params.max_steps = static_cast<int>(racing.max_steps());
      if (racing.has_start_offset_std())
        params.start_offset_std = racing.start_offset_std();
      if (racing.has_start_heading_std())
        params.start_heading_std = racing.start_heading_std();
      REMPS_ASSIGN_OR_RETURN(
          made, RacingCmdp::Create(
                    std::make_shared<const Track>(std::move(*track)), params));
      break;
    }
    case config::EnvironmentConfig::kScr: {
      REMPS_ASSIGN_OR_RETURN(made,
                             ScrEnvironment::Create(ToScrOptions(env.scr())));
      break;
    }
    case config::EnvironmentConfig::KIND_NOT_SET:
      return InvalidArgumentError("environment: no kind set");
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
  switch (env.kind_case()) {
    case config::EnvironmentConfig::kChain: {
      const ChainParams params = ToChainParams(env.chain());
      REMPS_RETURN_IF_ERROR(params.Validate());
      return std::unique_ptr<TransitionModel>(new ChainTransitionModel(params));
    }
    case config::EnvironmentConfig::kCartpole: {
      REMPS_ASSIGN_OR_RETURN(auto model, CartPoleTransitionModel::Create(
                                             ToCartPoleParams(env.cartpole())));
      return std::unique_ptr<TransitionModel>(
          new CartPoleTransitionModel(std::move(model)));
    }
    case config::EnvironmentConfig::kRacing:
    case config::EnvironmentConfig::kScr:
      return InvalidArgumentError(
          "the racing task has no exact model: fit one (remps collect, "
          "remps fit) and set model.learned_model_path");
    case config::EnvironmentConfig::KIND_NOT_SET:
      break;
  }
  return InvalidArgumentError("environment: no kind set");
}

Result<FiniteCmdpFamily> MakeFiniteFamily(
    const config::EnvironmentConfig& env) {
  if (env.kind_case() != config::EnvironmentConfig::kChain) {
    return InvalidArgumentError(
        "this algorithm needs a finite CMDP with a known model (the chain)");
  }
  const ChainParams params = ToChainParams(env.chain());
  REMPS_RETURN_IF_ERROR(params.Validate());
  return FiniteCmdpFamily([params](std::span<const double> omega) {
    return ChainFiniteCmdp(params, omega[0]);
  });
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
  if (env.kind_case() != config::EnvironmentConfig::kChain ||
      theta.size() != 1 || omega.size() != 1) {
    return std::nullopt;
  }
  const ChainParams params = ToChainParams(env.chain());
  if (!params.k_only_in_s1) {
    return ChainAverageRewardClosedForm(theta[0], omega[0],
                                        params.slip_ratio_k);
  }
  // The variant has no closed form; use the exact tools.
  const auto j = AverageReward(ChainFiniteCmdp(params, omega[0]),
                               ChainPolicyTable(theta[0]));
  return j ? std::optional<double>(*j) : std::nullopt;
}

}  // namespace remps
