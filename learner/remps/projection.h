// The REMPS projections (thesis §4.2.2, spec §3): weighted maximum likelihood
// that maps the reweighted sample distribution back onto the parametric policy
// and model spaces. Each is solved with L-BFGS
// (common/math/bounded_minimizer.h) on analytic gradients, warm-started at the
// current (θ, ω), keeping θ and ω inside their bounds, with an optional L2
// penalty on θ. The model enters only through TransitionModel, so an exact
// model and a learned one are interchangeable.
//
//   ProjectStateKernel  max Σ w_i log Σ_a' P_ω(s'_i|s_i,a') π_θ(a'|s_i) (finite
//   actions) ProjectDisjoint     max Σ w_i log π_θ(a_i|s_i)  and  max Σ w_i log
//   P_ω(s'_i|s_i,a_i) ProjectStationary   max Σ w_i log μ_{θ,ω}(s_i)
//   π_θ(a_i|s_i) P_ω(s'_i|s_i,a_i), with μ
//                       the exact stationary distribution (finite states and
//                       actions)
//
// The state kernel is a mixture over actions: where it cannot tell (θ, ω) apart
// (the chain, whose P^π(s1|s) depends on θ and ω only through one number), the
// projection returns kNotIdentifiable instead of an arbitrary point. The test
// compares the rank of the weighted Fisher information of the kernel likelihood
// with that of the joint policy × model likelihood at the start point.

#ifndef REMPS_LEARNER_REMPS_PROJECTION_H_
#define REMPS_LEARNER_REMPS_PROJECTION_H_

#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/cmdp/conf_mdp.h"
#include "common/model/transition_model.h"
#include "common/policy/policy.h"
#include "learner/remps/sample_set.h"

namespace remps {

// How the objective is evaluated: over blocks of samples through the
// batched policy and model methods (the default), or sample by sample through
// the per-sample ones, which is the reference the batched path is tested
// against.
enum class Evaluation { kBatched, kPerSample };

struct ProjectionInput {
  const WeightedSamples* samples = nullptr;
  const Policy* policy = nullptr;  // at the current θ (the warm start)
  const TransitionModel* model = nullptr;
  std::vector<double> omega;      // the current ω (the warm start)
  const EnvSpec* spec = nullptr;  // spaces and configuration bounds
  double policy_l2 = 0;           // adds policy_l2 · |θ|² to the loss
  // ProjectDisjoint only: ω moves by the difference between the weighted and
  // the unweighted maximum-likelihood configurations, not to the weighted
  // one. The samples were drawn under `omega`, so the unweighted estimate's
  // distance from it is the model's bias, which the difference cancels to
  // first order; with an exact model both give nearly the same ω.
  bool configuration_bias_correction = false;
  int num_threads = 1;
  int max_evaluations = 200;
  Evaluation evaluation = Evaluation::kBatched;
};

struct ProjectionResult {
  std::vector<double> theta;
  std::vector<double> omega;
  double initial_objective = 0;  // weighted mean log-likelihood at the start
  double final_objective = 0;    // … at the result (without the L2 term)
  int evaluations = 0;
  std::string description;
};

Result<ProjectionResult> ProjectStateKernel(const ProjectionInput& input);
Result<ProjectionResult> ProjectDisjoint(const ProjectionInput& input);
Result<ProjectionResult> ProjectStationary(const ProjectionInput& input);

// The loss ProjectStationary minimises (−log-likelihood + L2) at z = (θ, ω),
// with its gradient; exposed so that tests can check the gradient against
// finite differences.
Result<double> StationaryLoss(const ProjectionInput& input,
                              std::span<const double> z,
                              std::span<double> grad);

// The terms whose weighted log-likelihood a projection maximises: the state
// kernel over z = (θ, ω), the policy over z = θ, the model over z = ω.
enum class ProjectionTerm { kStateKernel, kPolicy, kModel };

// −Σ w_i ℓ_i (+ the L2 term for θ) at z, with its gradient, evaluated as
// input.evaluation says: the loss those projections minimise, exposed so that
// tests can check the batched path against the per-sample one.
Result<double> ProjectionLoss(const ProjectionInput& input, ProjectionTerm term,
                              std::span<const double> z,
                              std::span<double> grad);

// Projection of the policy alone (REPS): the policy half of ProjectDisjoint; ω
// is returned unchanged.
Result<ProjectionResult> ProjectPolicyOnly(const ProjectionInput& input);

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_PROJECTION_H_
