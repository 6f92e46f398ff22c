#include "common/environments/cartpole/cartpole_environment.h"

#include <cmath>

#include "common/environment_registry/environment_registry.h"
#include "common/model/cartpole_model.h"

namespace remps {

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

namespace {

Status ValidateCartPole(const EnvironmentArguments& args) {
  const auto& cp = args.config.cartpole();
  if (cp.has_action_noise_std()) {
    REMPS_RETURN_IF_ERROR(RequireFiniteNonNegative(
        cp.action_noise_std(), "environment.cartpole.action_noise_std"));
  }
  if (cp.has_state_noise_std()) {
    REMPS_RETURN_IF_ERROR(RequireFiniteNonNegative(
        cp.state_noise_std(), "environment.cartpole.state_noise_std"));
  }
  if (cp.has_max_steps() &&
      (cp.max_steps() == 0 || cp.max_steps() > 1'000'000)) {
    return OutOfRangeError(
        "environment.cartpole.max_steps must be in [1, 1000000], got " +
        std::to_string(cp.max_steps()));
  }
  return OkStatus();
}

Result<std::unique_ptr<ConfMdp>> MakeCartPole(
    const EnvironmentArguments& args) {
  REMPS_ASSIGN_OR_RETURN(
      auto made,
      CartPoleCmdp::Create(ToCartPoleParams(args.config.cartpole())));
  return std::unique_ptr<ConfMdp>(std::move(made));
}

Result<std::unique_ptr<TransitionModel>> MakeCartPoleModel(
    const EnvironmentArguments& args) {
  REMPS_ASSIGN_OR_RETURN(auto model,
                         CartPoleTransitionModel::Create(
                             ToCartPoleParams(args.config.cartpole())));
  return std::unique_ptr<TransitionModel>(
      new CartPoleTransitionModel(std::move(model)));
}

REMPS_REGISTER_ENVIRONMENT((EnvironmentRegistration{
    .name = "cartpole",
    .summary = "the cart-pole whose push force is configured (§5.2)",
    .validate = ValidateCartPole,
    .make = MakeCartPole,
    .make_exact_model = MakeCartPoleModel}));

}  // namespace
}  // namespace remps
