// Exact (infinite-sample) REMPS for finite CMDPs with a known model (thesis
// Fig. 5.4): the dual is solved on the exact d^{P,π}(s, a, s') = μ(s) π(a|s)
// P(s'|s,a) instead of a sample set, and the reweighted distribution is
// projected exactly onto the stationary distributions of the parametric family.
// The primal (the value of the unprojected reweighted distribution) and the
// projected J can then be compared without sampling noise.

#ifndef REMPS_LEARNER_REMPS_EXACT_REMPS_H_
#define REMPS_LEARNER_REMPS_EXACT_REMPS_H_

#include <memory>

#include "common/cmdp/conf_mdp.h"
#include "common/cmdp/finite_cmdp.h"
#include "common/model/transition_model.h"
#include "common/policy/policy.h"
#include "learner/algorithm/algorithm.h"

namespace remps {

struct ExactRempsOptions {
  double epsilon = 1e-3;
  double policy_l2 = 0;
};

class ExactRempsAlgorithm final : public Algorithm {
 public:
  ExactRempsAlgorithm(const ExactRempsOptions& options,
                      std::unique_ptr<Policy> policy,
                      std::shared_ptr<const TransitionModel> model,
                      FiniteCmdpFamily family, EnvSpec spec);

  std::string name() const override { return "exact-remps"; }
  bool uses_samples() const override { return false; }
  Result<IterationResult> Step(const IterationContext& context) override;
  void SaveState(state::Checkpoint&) const override {}
  Status RestoreState(const state::Checkpoint&) override { return OkStatus(); }

 private:
  ExactRempsOptions options_;
  std::unique_ptr<Policy> policy_;
  std::shared_ptr<const TransitionModel> model_;
  FiniteCmdpFamily family_;
  EnvSpec spec_;
};

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_EXACT_REMPS_H_
