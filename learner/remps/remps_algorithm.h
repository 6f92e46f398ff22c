// REMPS (thesis Algorithm 6) over a sample set: the dual reweights the
// transitions by exp(r/η) within the KL bound ε, then one of the projections
// maps the reweighted distribution back to (θ, ω). With `policy_only`, ω is
// kept and only the policy is projected: that is REPS (thesis §3.2), the
// baseline with a fixed configuration.

#ifndef REMPS_LEARNER_REMPS_REMPS_ALGORITHM_H_
#define REMPS_LEARNER_REMPS_REMPS_ALGORITHM_H_

#include <memory>
#include <optional>

#include "common/cmdp/conf_mdp.h"
#include "common/model/transition_model.h"
#include "common/policy/policy.h"
#include "learner/algorithm/algorithm.h"
#include "learner/remps/adaptive_epsilon.h"
#include "learner/remps/dual.h"
#include "learner/remps/sample_set.h"

namespace remps {

enum class Projection { kStationary, kStateKernel, kDisjoint, kPolicyOnly };

struct RempsOptions {
  double epsilon = 1e-3;
  double dual_regularisation = 0;
  Projection projection = Projection::kStateKernel;
  double policy_l2 = 0;
  bool configuration_bias_correction = false;  // disjoint projection only
  int num_threads = 1;
  int max_projection_evaluations = 200;
  // Set: ε adapts from `epsilon` within the options' bounds.
  std::optional<AdaptiveEpsilonOptions> adaptive_epsilon;
};

// Copies the dual's diagnostics (primal, η, KL, effective sample size) into a
// result.
void RecordDual(const DualSolution& dual, IterationResult& result);

class RempsAlgorithm final : public Algorithm {
 public:
  // The policy is a prototype (cloned); the model and spec must outlive the
  // algorithm.
  RempsAlgorithm(const RempsOptions& options, std::unique_ptr<Policy> policy,
                 std::shared_ptr<const TransitionModel> model, EnvSpec spec);

  std::string name() const override;
  Result<IterationResult> Step(const IterationContext& context) override;
  void SaveState(state::Checkpoint& checkpoint) const override;
  Status RestoreState(const state::Checkpoint& checkpoint) override;

 private:
  RempsOptions options_;
  std::unique_ptr<Policy> policy_;
  std::shared_ptr<const TransitionModel> model_;
  EnvSpec spec_;
  double last_dual_x_ = 0;  // warm start of the dual
  std::optional<AdaptiveEpsilon> adaptive_;
  // Per-iteration buffers, kept so that their pages are reused.
  std::vector<double> rewards_;
  WeightedSamples samples_;
};

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_REMPS_ALGORITHM_H_
