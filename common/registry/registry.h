// Builds environments, exact models and policies from their config messages
// (idl/experiment.proto), applying the documented defaults in one place. The
// environments are those registered by name
// (common/environment_registry/environment_registry.h); every program that
// links this library has all of common/environments/. Every factory returns
// an error, never a half-built object, for input that
// ValidateExperimentConfig() would reject.

#ifndef REMPS_COMMON_REGISTRY_REGISTRY_H_
#define REMPS_COMMON_REGISTRY_REGISTRY_H_

#include <memory>
#include <optional>
#include <vector>

#include "common/cmdp/conf_mdp.h"
#include "common/cmdp/finite_cmdp.h"
#include "common/environment_registry/environment_registry.h"
#include "common/environments/cartpole/cartpole_environment.h"
#include "common/environments/chain/chain_environment.h"
#include "common/environments/scr/scr_environment_registration.h"
#include "common/model/transition_model.h"
#include "common/policy/policy.h"
#include "experiment.pb.h"

namespace remps {

// The environment, configured with environment.initial_omega (or its default
// ω).
Result<std::unique_ptr<ConfMdp>> MakeEnvironment(
    const config::EnvironmentConfig& env);

// The environment's exact transition model, where its registration has one
// (chain, cart-pole).
Result<std::unique_ptr<TransitionModel>> MakeExactModel(
    const config::EnvironmentConfig& env);

// The exact tables of a finite environment as a function of ω (the chain);
// fails for environments without a finite known model.
Result<FiniteCmdpFamily> MakeFiniteFamily(const config::EnvironmentConfig& env);

// The policy for an environment with `spec`; `seed` initialises random weights.
Result<std::unique_ptr<Policy>> MakePolicy(const config::PolicyConfig& policy,
                                           const EnvSpec& spec, uint64_t seed);

// The exact average reward J(θ, ω) where the registration knows it (the
// chain); nullopt elsewhere, and for an invalid config.
std::optional<double> ExactAverageReward(const config::EnvironmentConfig& env,
                                         std::span<const double> theta,
                                         std::span<const double> omega);

}  // namespace remps

#endif  // REMPS_COMMON_REGISTRY_REGISTRY_H_
