// What a REMPS step's projected parameters can keep of the dual's promise: the
// mean reward per transition of the sample set reweighted from where it was
// drawn, (θ, ω), to the projected (θ', ω'), by self-normalised importance
// sampling with per-transition weights
//
//   w_i ∝ π_θ'(a_i|s_i) / μ(a_i|s_i) · P_ω'(s'_i|s_i, a_i) / P_ω(s'_i|s_i,
//   a_i),
//
// μ the behaviour policy the batch recorded. The state distribution is kept,
// as the REMPS objective keeps it. Without a model (REPS) or with ω' = ω only
// the policy ratio applies. The adaptive KL bound's "projected" prediction
// (learner/remps/adaptive_epsilon.h) compares the next batch with it.

#ifndef REMPS_LEARNER_REMPS_PROJECTED_REWARD_H_
#define REMPS_LEARNER_REMPS_PROJECTED_REWARD_H_

#include <span>

#include "common/model/transition_model.h"
#include "common/policy/policy.h"
#include "common/rollout/transition_batch.h"

namespace remps {

// `policy` holds θ'. NaN when no weight is positive and finite.
double ProjectedRewardMean(const TransitionBatch& batch, const Policy& policy,
                           const TransitionModel* model,
                           std::span<const double> omega,
                           std::span<const double> projected_omega);

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_PROJECTED_REWARD_H_
