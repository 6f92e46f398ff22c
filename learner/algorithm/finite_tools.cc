#include "learner/algorithm/finite_tools.h"

#include <cmath>

namespace remps {
namespace {

Status RequireFinite(const EnvSpec& spec) {
  if (!spec.observation_space.is_finite() ||
      spec.action_space.kind() != Space::Kind::kDiscrete) {
    return InvalidArgumentError(spec.name +
                                " has no finite state and action spaces");
  }
  return OkStatus();
}

}  // namespace

Result<TabularPolicy> TabularPolicyOf(const Policy& policy,
                                      const EnvSpec& spec) {
  REMPS_RETURN_IF_ERROR(RequireFinite(spec));
  const int S = spec.observation_space.num_values(),
            A = spec.action_space.num_values();
  TabularPolicy table(S, A);
  std::vector<double> state(spec.observation_space.dim()), action(1);
  for (int s = 0; s < S; ++s) {
    spec.observation_space.ElementAt(s, state);
    for (int a = 0; a < A; ++a) {
      action[0] = a;
      table(s, a) = std::exp(policy.LogProb(state, action));
    }
  }
  return table;
}

Result<EnumeratedTransitions> EnumerateTransitions(const FiniteCmdp& cmdp,
                                                   const TabularPolicy& policy,
                                                   const EnvSpec& spec) {
  REMPS_RETURN_IF_ERROR(RequireFinite(spec));
  REMPS_RETURN_IF_ERROR(cmdp.Validate());
  REMPS_RETURN_IF_ERROR(ValidatePolicy(cmdp, policy));
  REMPS_ASSIGN_OR_RETURN(const Eigen::VectorXd mu,
                         StationaryDistribution(StateKernel(cmdp, policy)));
  const int S = cmdp.num_states, A = cmdp.num_actions;
  EnumeratedTransitions out{TransitionBatch(spec.observation_space.dim(), 1,
                                            static_cast<size_t>(S) * A * S),
                            {}};
  std::vector<double> state(spec.observation_space.dim()), next(state.size()),
      action(1);
  for (int s = 0; s < S; ++s) {
    spec.observation_space.ElementAt(s, state);
    for (int a = 0; a < A; ++a) {
      action[0] = a;
      for (int s2 = 0; s2 < S; ++s2) {
        spec.observation_space.ElementAt(s2, next);
        out.batch.Append(state, action, next, cmdp.reward[a](s, s2),
                         DoneFlag::kRunning, 0, std::log(policy(s, a)));
        out.probabilities.push_back(mu(s) * policy(s, a) *
                                    cmdp.transition[a](s, s2));
      }
    }
  }
  return out;
}

}  // namespace remps
