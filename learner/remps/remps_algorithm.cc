#include "learner/remps/remps_algorithm.h"

#include <chrono>

#include "learner/remps/projected_reward.h"
#include "learner/remps/projection.h"
#include "learner/remps/sample_set.h"

namespace remps {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

void RecordDual(const DualSolution& dual, IterationResult& result) {
  result.primal = dual.primal;
  result.eta = dual.eta;
  result.kl = dual.kl;
  result.ess = dual.effective_sample_size;
}

RempsAlgorithm::RempsAlgorithm(const RempsOptions& options,
                               std::unique_ptr<Policy> policy,
                               std::shared_ptr<const TransitionModel> model,
                               EnvSpec spec)
    : options_(options),
      policy_(std::move(policy)),
      model_(std::move(model)),
      spec_(std::move(spec)) {
  if (options_.adaptive_epsilon)
    adaptive_.emplace(*options_.adaptive_epsilon, options_.epsilon);
}

std::string RempsAlgorithm::name() const {
  return options_.projection == Projection::kPolicyOnly ? "reps" : "remps";
}

Result<IterationResult> RempsAlgorithm::Step(const IterationContext& context) {
  if (context.samples == nullptr || context.samples->size() == 0) {
    return InvalidArgumentError(name() + ": the iteration has no samples");
  }
  const TransitionBatch& batch = *context.samples;
  REMPS_RETURN_IF_ERROR(policy_->SetParams(context.theta));
  std::vector<double>& rewards = rewards_;
  rewards.resize(batch.size());
  double reward_sum = 0;
  for (size_t i = 0; i < batch.size(); ++i) {
    rewards[i] = batch.reward(i);
    reward_sum += rewards[i];
  }
  const double reward_mean = reward_sum / static_cast<double>(batch.size());
  const double epsilon =
      adaptive_ ? adaptive_->Before(reward_mean) : options_.epsilon;

  const auto dual_start = std::chrono::steady_clock::now();
  REMPS_ASSIGN_OR_RETURN(
      const DualSolution dual,
      SolveDual(rewards, {},
                {.epsilon = epsilon,
                 .regularisation = options_.dual_regularisation,
                 .initial_x = last_dual_x_}));
  IterationResult result;
  result.optimisation_s = SecondsSince(dual_start);
  RecordDual(dual, result);

  const auto projection_start = std::chrono::steady_clock::now();
  REMPS_RETURN_IF_ERROR(samples_.Assign(batch, dual.weights));
  const WeightedSamples& samples = samples_;
  const ProjectionInput input{
      .samples = &samples,
      .policy = policy_.get(),
      .model = model_.get(),
      .omega = {context.omega.begin(), context.omega.end()},
      .spec = &spec_,
      .policy_l2 = options_.policy_l2,
      .configuration_bias_correction = options_.configuration_bias_correction,
      .num_threads = options_.num_threads,
      .max_evaluations = options_.max_projection_evaluations};
  Result<ProjectionResult> projected = [&]() {
    switch (options_.projection) {
      case Projection::kStationary:
        return ProjectStationary(input);
      case Projection::kStateKernel:
        return ProjectStateKernel(input);
      case Projection::kDisjoint:
        return ProjectDisjoint(input);
      case Projection::kPolicyOnly:
        return ProjectPolicyOnly(input);
    }
    return ProjectStateKernel(input);
  }();
  if (!projected)
    return std::unexpected(
        projected.error().WithContext(name() + " projection"));
  result.projection_s = SecondsSince(projection_start);
  result.projection_evaluations = projected->evaluations;
  if (adaptive_) {
    double promise = dual.primal;
    if (adaptive_->projected_prediction()) {
      REMPS_RETURN_IF_ERROR(policy_->SetParams(projected->theta));
      promise = ProjectedRewardMean(batch, *policy_, model_.get(),
                                    context.omega, projected->omega);
    }
    adaptive_->After(promise, reward_mean);
  }
  result.theta = std::move(projected->theta);
  result.omega = std::move(projected->omega);
  result.description =
      "dual: " + dual.description + "; projection: " + projected->description;
  if (std::isfinite(dual.x) && dual.x > 0) last_dual_x_ = dual.x;
  return result;
}

void RempsAlgorithm::SaveState(state::Checkpoint& checkpoint) const {
  checkpoint.set_last_dual_x(last_dual_x_);
  if (!adaptive_) return;
  const AdaptiveEpsilon::State s = adaptive_->state();
  auto& saved = *checkpoint.mutable_adaptive_epsilon();
  saved.set_epsilon(s.epsilon);
  if (s.last_primal) saved.set_last_primal(*s.last_primal);
  if (s.last_reward_mean) saved.set_last_reward_mean(*s.last_reward_mean);
}

Status RempsAlgorithm::RestoreState(const state::Checkpoint& checkpoint) {
  if (!(std::isfinite(checkpoint.last_dual_x()) &&
        checkpoint.last_dual_x() >= 0)) {
    return InvalidArgumentError(
        "checkpoint: last_dual_x must be finite and >= 0");
  }
  last_dual_x_ = checkpoint.last_dual_x();
  if (!adaptive_) return OkStatus();
  const auto& saved = checkpoint.adaptive_epsilon();
  if (saved.epsilon() == 0) {
    return InvalidArgumentError(
        "checkpoint: the run had no adaptive KL bound; its config now has one");
  }
  AdaptiveEpsilon::State s{.epsilon = saved.epsilon()};
  if (saved.has_last_primal()) s.last_primal = saved.last_primal();
  if (saved.has_last_reward_mean())
    s.last_reward_mean = saved.last_reward_mean();
  return adaptive_->Restore(s);
}

}  // namespace remps
