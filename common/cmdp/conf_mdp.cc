#include "common/cmdp/conf_mdp.h"

namespace remps {

Result<StepOutcome> CheckedStep(ConfMdp& env, std::span<const double> action,
                                Rng& rng, std::span<double> observation) {
  if (!env.episode_running()) {
    return FailedPreconditionError(
        "step called with no running episode; call Reset() first");
  }
  REMPS_RETURN_IF_ERROR(env.spec().action_space.Validate(action, "action"));
  const int obs_dim = env.spec().observation_space.dim();
  if (static_cast<int>(observation.size()) != obs_dim) {
    return InvalidArgumentError("observation buffer has " +
                                std::to_string(observation.size()) +
                                " values; expected " + std::to_string(obs_dim));
  }
  return env.Step(action, rng, observation);
}

}  // namespace remps
