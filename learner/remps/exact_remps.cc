#include "learner/remps/exact_remps.h"

#include <chrono>

#include "learner/algorithm/finite_tools.h"
#include "learner/remps/dual.h"
#include "learner/remps/projection.h"
#include "learner/remps/remps_algorithm.h"
#include "learner/remps/sample_set.h"

namespace remps {

ExactRempsAlgorithm::ExactRempsAlgorithm(
    const ExactRempsOptions& options, std::unique_ptr<Policy> policy,
    std::shared_ptr<const TransitionModel> model, FiniteCmdpFamily family,
    EnvSpec spec)
    : options_(options),
      policy_(std::move(policy)),
      model_(std::move(model)),
      family_(std::move(family)),
      spec_(std::move(spec)) {}

Result<IterationResult> ExactRempsAlgorithm::Step(
    const IterationContext& context) {
  REMPS_RETURN_IF_ERROR(policy_->SetParams(context.theta));
  REMPS_RETURN_IF_ERROR(spec_.configuration_space.Validate(context.omega));
  const auto start = std::chrono::steady_clock::now();
  REMPS_ASSIGN_OR_RETURN(const TabularPolicy table,
                         TabularPolicyOf(*policy_, spec_));
  REMPS_ASSIGN_OR_RETURN(
      const EnumeratedTransitions cells,
      EnumerateTransitions(family_(context.omega), table, spec_));
  std::vector<double> rewards(cells.batch.size());
  for (size_t i = 0; i < rewards.size(); ++i)
    rewards[i] = cells.batch.reward(i);
  REMPS_ASSIGN_OR_RETURN(
      const DualSolution dual,
      SolveDual(rewards, cells.probabilities, {.epsilon = options_.epsilon}));
  IterationResult result;
  result.optimisation_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  RecordDual(dual, result);
  const auto projection_start = std::chrono::steady_clock::now();
  REMPS_ASSIGN_OR_RETURN(const WeightedSamples weighted,
                         WeightedSamples::Create(cells.batch, dual.weights));
  REMPS_ASSIGN_OR_RETURN(
      const ProjectionResult projected,
      ProjectStationary({.samples = &weighted,
                         .policy = policy_.get(),
                         .model = model_.get(),
                         .omega = {context.omega.begin(), context.omega.end()},
                         .spec = &spec_,
                         .policy_l2 = options_.policy_l2}));
  result.projection_s = std::chrono::duration<double>(
                            std::chrono::steady_clock::now() - projection_start)
                            .count();
  result.theta = projected.theta;
  result.omega = projected.omega;
  result.description =
      "dual: " + dual.description + "; projection: " + projected.description;
  return result;
}

}  // namespace remps
