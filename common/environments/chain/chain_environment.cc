#include "common/environments/chain/chain_environment.h"

#include "common/environment_registry/environment_registry.h"
#include "common/model/chain_model.h"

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

namespace {

Status ValidateChain(const EnvironmentArguments& args) {
  const auto& chain = args.config.chain();
  if (chain.has_slip_ratio_k() &&
      !(chain.slip_ratio_k() >= 0 && chain.slip_ratio_k() <= 1)) {
    return OutOfRangeError(
        "environment.chain.slip_ratio_k must be in [0, 1], got " +
        std::to_string(chain.slip_ratio_k()));
  }
  if (chain.has_episode_length() &&
      (chain.episode_length() == 0 || chain.episode_length() > 1'000'000)) {
    return OutOfRangeError(
        "environment.chain.episode_length must be in [1, 1000000], got " +
        std::to_string(chain.episode_length()));
  }
  return OkStatus();
}

Result<std::unique_ptr<ConfMdp>> MakeChain(const EnvironmentArguments& args) {
  REMPS_ASSIGN_OR_RETURN(auto made,
                         ChainCmdp::Create(ToChainParams(args.config.chain())));
  return std::unique_ptr<ConfMdp>(std::move(made));
}

Result<std::unique_ptr<TransitionModel>> MakeChainModel(
    const EnvironmentArguments& args) {
  const ChainParams params = ToChainParams(args.config.chain());
  REMPS_RETURN_IF_ERROR(params.Validate());
  return std::unique_ptr<TransitionModel>(new ChainTransitionModel(params));
}

Result<FiniteCmdpFamily> MakeChainFamily(const EnvironmentArguments& args) {
  const ChainParams params = ToChainParams(args.config.chain());
  REMPS_RETURN_IF_ERROR(params.Validate());
  return FiniteCmdpFamily([params](std::span<const double> omega) {
    return ChainFiniteCmdp(params, omega[0]);
  });
}

std::optional<double> ChainAverageReward(const EnvironmentArguments& args,
                                         std::span<const double> theta,
                                         std::span<const double> omega) {
  if (theta.size() != 1 || omega.size() != 1) return std::nullopt;
  const ChainParams params = ToChainParams(args.config.chain());
  if (!params.k_only_in_s1) {
    return ChainAverageRewardClosedForm(theta[0], omega[0],
                                        params.slip_ratio_k);
  }
  // The variant has no closed form; use the exact tools.
  const auto j = AverageReward(ChainFiniteCmdp(params, omega[0]),
                               ChainPolicyTable(theta[0]));
  return j ? std::optional<double>(*j) : std::nullopt;
}

REMPS_REGISTER_ENVIRONMENT((EnvironmentRegistration{
    .name = "chain",
    .summary = "the two-state configurable chain of the thesis (§5.1)",
    .validate = ValidateChain,
    .make = MakeChain,
    .make_exact_model = MakeChainModel,
    .make_finite_family = MakeChainFamily,
    .exact_average_reward = ChainAverageReward}));

}  // namespace
}  // namespace remps
