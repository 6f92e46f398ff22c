#include "learner/remps/sample_set.h"

#include <algorithm>
#include <cmath>

namespace remps {

Result<WeightedSamples> WeightedSamples::Create(
    const TransitionBatch& batch, std::span<const double> weights) {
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
  WeightedSamples samples;
  samples.state_dim_ = batch.state_dim();
  samples.action_dim_ = batch.action_dim();
  const size_t n = batch.size();
  samples.states_.resize(n * batch.state_dim());
  samples.next_states_.resize(n * batch.state_dim());
  samples.actions_.resize(n * batch.action_dim());
  samples.weights_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < batch.state_dim(); ++k) {
      samples.states_[i * batch.state_dim() + k] = batch.state(i)[k];
      samples.next_states_[i * batch.state_dim() + k] = batch.next_state(i)[k];
    }
    for (int k = 0; k < batch.action_dim(); ++k) {
      samples.actions_[i * batch.action_dim() + k] = batch.action(i)[k];
    }
    samples.weights_[i] = weights[i] / total;
  }
  return samples;
}

WeightedSamples WeightedSamples::WithUniformWeights() const {
  WeightedSamples uniform = *this;
  std::fill(uniform.weights_.begin(), uniform.weights_.end(),
            1.0 / static_cast<double>(size()));
  return uniform;
}

}  // namespace remps
