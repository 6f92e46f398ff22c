// Bridges between the sample-based interfaces (Policy, TransitionBatch) and the
// exact finite-CMDP tables (common/cmdp/finite_cmdp.h), for the model-based
// algorithms.

#ifndef REMPS_LEARNER_ALGORITHM_FINITE_TOOLS_H_
#define REMPS_LEARNER_ALGORITHM_FINITE_TOOLS_H_

#include <vector>

#include "common/cmdp/conf_mdp.h"
#include "common/cmdp/finite_cmdp.h"
#include "common/policy/policy.h"
#include "common/rollout/transition_batch.h"

namespace remps {

// π(a|s) of `policy` over the finite states and actions of `spec`.
Result<TabularPolicy> TabularPolicyOf(const Policy& policy,
                                      const EnvSpec& spec);

// Every (s, a, s') cell of a finite CMDP as one transition, with its reward, in
// the order s, a, s'; `probabilities` receives μ(s) π(a|s) P(s'|s,a) (the exact
// d^{P,π}(s, a, s') under the stationary μ).
struct EnumeratedTransitions {
  TransitionBatch batch;
  std::vector<double> probabilities;
};
Result<EnumeratedTransitions> EnumerateTransitions(const FiniteCmdp& cmdp,
                                                   const TabularPolicy& policy,
                                                   const EnvSpec& spec);

}  // namespace remps

#endif  // REMPS_LEARNER_ALGORITHM_FINITE_TOOLS_H_
