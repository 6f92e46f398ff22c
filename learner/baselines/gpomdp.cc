#include "learner/baselines/gpomdp.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace remps {
namespace {

std::vector<double> Rewards(const TransitionBatch& batch, bool standardise,
                            bool scale_only) {
  std::vector<double> r(batch.size());
  double mean = 0;
  for (size_t i = 0; i < r.size(); ++i) mean += r[i] = batch.reward(i);
  mean /= r.size();
  if (!standardise) return r;
  double var = 0;
  for (double x : r) var += (x - mean) * (x - mean);
  const double std = std::sqrt(var / r.size());
  const double shift = scale_only ? 0.0 : mean;
  for (double& x : r) x = std > 0 ? (x - shift) / std : (scale_only ? x : 0.0);
  return r;
}

}  // namespace

Result<GradientEstimate> EstimateGradient(const TransitionBatch& batch,
                                          Policy& policy,
                                          const TransitionModel& model,
                                          std::span<const double> omega,
                                          const GpomdpOptions& options) {
  if (batch.size() == 0) return InvalidArgumentError("gradient: no samples");
  if (policy.state_dim() != batch.state_dim() ||
      model.state_dim() != batch.state_dim() ||
      static_cast<int>(omega.size()) != model.configuration_dim()) {
    return InvalidArgumentError(
        "gradient: samples, policy, model and omega disagree on "
        "dimensions");
  }
  const int p = policy.num_params(), k = model.configuration_dim();
  const std::vector<double> rewards =
      Rewards(batch, options.standardise_rewards, options.scale_rewards_only);
  std::vector<double> s(batch.state_dim()), a(batch.action_dim()),
      next(batch.state_dim());
  std::vector<double> score(p + k), total_score(p + k), episode_grad(p + k),
      g(p + k);
  std::vector<double> sum(p + k, 0.0), sum_sq(p + k, 0.0);
  GradientEstimate estimate;
  size_t i = 0;
  while (i < batch.size()) {
    const uint64_t episode = batch.episode_id(i);
    std::fill(score.begin(), score.end(), 0.0);
    std::fill(episode_grad.begin(), episode_grad.end(), 0.0);
    double discount = 1, discounted_return = 0;
    for (; i < batch.size() && batch.episode_id(i) == episode; ++i) {
      std::copy(batch.state(i).begin(), batch.state(i).end(), s.begin());
      std::copy(batch.action(i).begin(), batch.action(i).end(), a.begin());
      std::copy(batch.next_state(i).begin(), batch.next_state(i).end(),
                next.begin());
      policy.LogProbGradient(s, a, std::span<double>(g).first(p));
      model.LogDensityGradient(s, a, next, omega,
                               std::span<double>(g).subspan(p));
      for (int j = 0; j < p + k; ++j) score[j] += g[j];
      const double term = discount * rewards[i];
      discounted_return += term;
      if (!options.reinforce) {
        for (int j = 0; j < p + k; ++j) episode_grad[j] += term * score[j];
      }
      discount *= options.discount;
    }
    if (options.reinforce) {
      for (int j = 0; j < p + k; ++j)
        episode_grad[j] = discounted_return * score[j];
    }
    for (int j = 0; j < p + k; ++j) {
      if (!std::isfinite(episode_grad[j])) {
        return MakeError(
            ErrorCode::kNumerical,
            "gradient: episode " + std::to_string(episode) +
                " has a non-finite score (an action or transition of "
                "probability zero)");
      }
      sum[j] += episode_grad[j];
      sum_sq[j] += episode_grad[j] * episode_grad[j];
    }
    ++estimate.episodes;
  }
  const double n = static_cast<double>(estimate.episodes);
  estimate.mean.resize(p + k);
  estimate.standard_error.resize(p + k);
  for (int j = 0; j < p + k; ++j) {
    estimate.mean[j] = sum[j] / n;
    const double var =
        n > 1 ? (sum_sq[j] / n - estimate.mean[j] * estimate.mean[j]) * n /
                    (n - 1)
              : 0;
    estimate.standard_error[j] = std::sqrt(std::max(var, 0.0) / n);
  }
  return estimate;
}

GpomdpAlgorithm::GpomdpAlgorithm(const GpomdpOptions& options,
                                 std::unique_ptr<Policy> policy,
                                 std::shared_ptr<const TransitionModel> model,
                                 EnvSpec spec)
    : options_(options),
      policy_(std::move(policy)),
      model_(std::move(model)),
      spec_(std::move(spec)),
      adam_(policy_->num_params() + model_->configuration_dim(),
            {.learning_rate = options.learning_rate}) {}

Result<IterationResult> GpomdpAlgorithm::Step(const IterationContext& context) {
  if (context.samples == nullptr)
    return InvalidArgumentError(name() + ": no samples");
  REMPS_RETURN_IF_ERROR(policy_->SetParams(context.theta));
  const auto start = std::chrono::steady_clock::now();
  REMPS_ASSIGN_OR_RETURN(const GradientEstimate gradient,
                         EstimateGradient(*context.samples, *policy_, *model_,
                                          context.omega, options_));
  IterationResult result;
  result.optimisation_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  std::vector<double> z(context.theta.begin(), context.theta.end());
  z.insert(z.end(), context.omega.begin(), context.omega.end());
  adam_.AscentStep(gradient.mean, z);
  const ParameterBounds bounds = policy_->bounds();
  const int p = policy_->num_params();
  for (int j = 0; j < p; ++j)
    z[j] = std::clamp(z[j], bounds.low[j], bounds.high[j]);
  const ConfigurationSpace& c = spec_.configuration_space;
  for (int j = 0; j < c.dim(); ++j)
    z[p + j] = std::clamp(z[p + j], c.low[j], c.high[j]);
  result.theta.assign(z.begin(), z.begin() + p);
  result.omega.assign(z.begin() + p, z.end());
  double norm = 0;
  for (double g : gradient.mean) norm += g * g;
  result.description = name() + ": " + std::to_string(gradient.episodes) +
                  " episodes, |gradient| = " + std::to_string(std::sqrt(norm));
  return result;
}

void GpomdpAlgorithm::SaveState(state::Checkpoint& checkpoint) const {
  auto* adam = checkpoint.mutable_adam();
  adam->clear_first_moment();
  adam->clear_second_moment();
  for (double m : adam_.first_moment()) adam->add_first_moment(m);
  for (double v : adam_.second_moment()) adam->add_second_moment(v);
  adam->set_steps(adam_.steps());
}

Status GpomdpAlgorithm::RestoreState(const state::Checkpoint& checkpoint) {
  const auto& adam = checkpoint.adam();
  return adam_.Restore(
      {adam.first_moment().begin(), adam.first_moment().end()},
      {adam.second_moment().begin(), adam.second_moment().end()}, adam.steps());
}

}  // namespace remps
