// G(PO)MDP and REINFORCE over (θ, ω) (thesis App. B, spec §4): likelihood-ratio
// gradients of the expected return in the policy and the configuration,
// followed by an Adam ascent step, with θ and ω clipped to their bounds.
//
//   G(PO)MDP   ĝ = ⟨ Σ_t γ^t r_t Σ_{k≤t} ∇ log(π_θ(a_k|s_k)
//   P_ω(s_{k+1}|s_k,a_k)) ⟩ REINFORCE  ĝ = ⟨ (Σ_k ∇ log(π_θ P_ω)) (Σ_t γ^t r_t)
//   ⟩
//
// averaged over the episodes of the sample set (an episode cut by the budget
// counts as a shorter horizon). Rewards are standardised over the batch when
// asked (the thesis setting); there is no baseline. Standardising subtracts
// the batch mean m from every step's reward, so with episodes of varying
// length the estimate follows ∇(J − m·E[T]), not ∇J; `scale_rewards_only`
// divides by the standard deviation alone, which keeps ∇J's direction.

#ifndef REMPS_LEARNER_BASELINES_GPOMDP_H_
#define REMPS_LEARNER_BASELINES_GPOMDP_H_

#include <memory>

#include "common/cmdp/conf_mdp.h"
#include "common/math/adam.h"
#include "common/model/transition_model.h"
#include "common/policy/policy.h"
#include "learner/algorithm/algorithm.h"

namespace remps {

struct GpomdpOptions {
  double learning_rate = 1e-2;
  double discount = 1.0;
  bool standardise_rewards = true;
  bool scale_rewards_only = false;  // with standardise_rewards: no mean shift
  bool reinforce = false;
};

// The gradient estimate with its per-episode spread.
struct GradientEstimate {
  std::vector<double> mean;            // (∇θ, ∇ω)
  std::vector<double> standard_error;  // of the mean, over episodes
  size_t episodes = 0;
};

// Estimates the gradient from `batch` at (θ, ω). Fails on empty input or
// mismatched dimensions.
Result<GradientEstimate> EstimateGradient(const TransitionBatch& batch,
                                          Policy& policy,
                                          const TransitionModel& model,
                                          std::span<const double> omega,
                                          const GpomdpOptions& options);

class GpomdpAlgorithm final : public Algorithm {
 public:
  GpomdpAlgorithm(const GpomdpOptions& options, std::unique_ptr<Policy> policy,
                  std::shared_ptr<const TransitionModel> model, EnvSpec spec);

  std::string name() const override {
    return options_.reinforce ? "reinforce" : "gpomdp";
  }
  Result<IterationResult> Step(const IterationContext& context) override;
  void SaveState(state::Checkpoint& checkpoint) const override;
  Status RestoreState(const state::Checkpoint& checkpoint) override;

 private:
  GpomdpOptions options_;
  std::unique_ptr<Policy> policy_;
  std::shared_ptr<const TransitionModel> model_;
  EnvSpec spec_;
  Adam adam_;
};

}  // namespace remps

#endif  // REMPS_LEARNER_BASELINES_GPOMDP_H_
