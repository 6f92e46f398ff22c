// Whether the state-kernel projection can identify (θ, ω) on a finite CMDP.
//
// The kernel P^π_ω(s'|s) = Σ_a π_θ(a|s) P_ω(s'|s,a) may depend on (θ, ω)
// through fewer functions than the policy and the model do (on the chain both
// states share the one number θ(1 − ω) + (1 − θ)kω). The test compares the
// generic rank of the Jacobian of the kernel with that of the pair (policy
// table, model table), each the largest rank seen at a few parameter points
// drawn around the current one (so that an accidental degeneracy at one point,
// such as the chain's line θ + ω = 1, does not decide).

#ifndef REMPS_LEARNER_REMPS_IDENTIFIABILITY_H_
#define REMPS_LEARNER_REMPS_IDENTIFIABILITY_H_

#include <span>

#include "common/base/status.h"
#include "common/cmdp/conf_mdp.h"
#include "common/model/transition_model.h"
#include "common/policy/policy.h"

namespace remps {

struct KernelRanks {
  int kernel = 0;  // generic rank of ∂P^π/∂(θ, ω)
  int joint = 0;   // generic rank of ∂(π, P)/∂(θ, ω)
};

// Requires finite states and actions. Fails on other spaces.
Result<KernelRanks> FiniteKernelRanks(const EnvSpec& spec, const Policy& policy,
                                      const TransitionModel& model,
                                      std::span<const double> omega);

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_IDENTIFIABILITY_H_
