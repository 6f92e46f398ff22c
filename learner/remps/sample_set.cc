#include "learner/remps/sample_set.h"

#include <algorithm>
#include <cmath>

namespace remps {

Result<WeightedSamples> WeightedSamples::Create(
    const TransitionBatch& batch, std::span<const double> weights) {
  WeightedSamples samples;
  REMPS_RETURN_IF_ERROR(samples.Assign(batch, weights));
  return samples;
}

Status WeightedSamples::Assign(const TransitionBatch& batch,
                               std::span<const double> weights) {
  weights_.clear();
  if (weights.size() != batch.size()) {
    return InvalidArgumentError(
        "projection: " + std::to_string(weights.size()) + " weights for " +
        std::to_string(batch.size()) + " transitions");
  }
  double total = 0;
  for (double w : weights) {
    if (!(std::isfinite(w) && w >= 0)) {
      return InvalidArgumentError(
          "projection: weights must be finite and >= 0");
    }
    total += w;
  }
  if (!(total > 0))
    return InvalidArgumentError("projection: all weights are zero");
  state_dim_ = batch.state_dim();
  action_dim_ = batch.action_dim();
  const size_t n = batch.size();
  states_.resize(n * batch.state_dim());
  next_states_.resize(n * batch.state_dim());
  actions_.resize(n * batch.action_dim());
  state_columns_.resize(n * batch.state_dim());
  action_columns_.resize(n * batch.action_dim());
  weights_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < batch.state_dim(); ++k) {
      states_[i * batch.state_dim() + k] = batch.state(i)[k];
      state_columns_[k * n + i] = batch.state(i)[k];
      next_states_[i * batch.state_dim() + k] = batch.next_state(i)[k];
    }
    for (int k = 0; k < batch.action_dim(); ++k) {
      actions_[i * batch.action_dim() + k] = batch.action(i)[k];
      action_columns_[k * n + i] = batch.action(i)[k];
    }
    weights_[i] = weights[i] / total;
  }
  return OkStatus();
}

WeightedSamples WeightedSamples::WithUniformWeights() const {
  WeightedSamples uniform = *this;
  std::fill(uniform.weights_.begin(), uniform.weights_.end(),
            1.0 / static_cast<double>(size()));
  return uniform;
}

}  // namespace remps
