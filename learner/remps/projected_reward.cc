#include "learner/remps/projected_reward.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace remps {

double ProjectedRewardMean(const TransitionBatch& batch, const Policy& policy,
                           const TransitionModel* model,
                           std::span<const double> omega,
                           std::span<const double> projected_omega) {
  const bool configuration_moved =
      model != nullptr &&
      !std::equal(omega.begin(), omega.end(), projected_omega.begin(),
                  projected_omega.end());
  const size_t n = batch.size();
  std::vector<double> log_weights(n);
  std::vector<double> s(batch.state_dim()), a(batch.action_dim()),
      s_next(batch.state_dim());
  double max_log_weight = -INFINITY;
  for (size_t i = 0; i < n; ++i) {
    std::copy_n(batch.state(i).begin(), s.size(), s.begin());
    std::copy_n(batch.action(i).begin(), a.size(), a.begin());
    double log_weight = policy.LogProb(s, a) - batch.behaviour_log_prob(i);
    if (configuration_moved) {
      std::copy_n(batch.next_state(i).begin(), s_next.size(), s_next.begin());
      log_weight += model->LogDensity(s, a, s_next, projected_omega) -
                    model->LogDensity(s, a, s_next, omega);
    }
    log_weights[i] = std::isnan(log_weight) ? -INFINITY : log_weight;
    max_log_weight = std::max(max_log_weight, log_weights[i]);
  }
  if (!std::isfinite(max_log_weight)) return NAN;
  double weight_sum = 0, weighted_reward = 0;
  for (size_t i = 0; i < n; ++i) {
    const double w = std::exp(log_weights[i] - max_log_weight);
    weight_sum += w;
    weighted_reward += w * batch.reward(i);
  }
  return weighted_reward / weight_sum;
}

}  // namespace remps
