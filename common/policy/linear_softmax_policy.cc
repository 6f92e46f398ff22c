#include "common/policy/linear_softmax_policy.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/base/check.h"
#include "common/math/log_sum_exp.h"

namespace remps {

Result<std::unique_ptr<LinearSoftmaxPolicy>> LinearSoftmaxPolicy::Create(
    int state_dim, int num_actions) {
  if (state_dim <= 0 || num_actions < 2) {
    return InvalidArgumentError(
        "linear softmax policy needs state_dim > 0 and at least 2 actions, "
        "got " +
        std::to_string(state_dim) + " and " + std::to_string(num_actions));
  }
  return std::unique_ptr<LinearSoftmaxPolicy>(
      new LinearSoftmaxPolicy(state_dim, num_actions));
}

LinearSoftmaxPolicy::LinearSoftmaxPolicy(int state_dim, int num_actions)
    : state_dim_(state_dim),
      num_actions_(num_actions),
      theta_(num_actions * (state_dim + 1), 0.0),
      logits_(num_actions),
      probabilities_(num_actions) {}

ParameterBounds LinearSoftmaxPolicy::bounds() const {
  const double inf = std::numeric_limits<double>::infinity();
  return {std::vector<double>(theta_.size(), -inf),
          std::vector<double>(theta_.size(), inf)};
}

Status LinearSoftmaxPolicy::SetParams(std::span<const double> theta) {
  REMPS_RETURN_IF_ERROR(ValidateParams(theta, bounds()));
  std::copy(theta.begin(), theta.end(), theta_.begin());
  return OkStatus();
}

double LinearSoftmaxPolicy::Probabilities(
    std::span<const double> state, std::span<double> probabilities) const {
  const int stride = state_dim_ + 1;
  for (int a = 0; a < num_actions_; ++a) {
    const double* w = theta_.data() + a * stride;
    double logit = w[state_dim_];
    for (int i = 0; i < state_dim_; ++i) logit += w[i] * state[i];
    logits_[a] = logit;
  }
  return Softmax(logits_, probabilities);
}

double LinearSoftmaxPolicy::Sample(std::span<const double> state, Rng& rng,
                                   std::span<double> action) const {
  // The hot path of every discrete-action rollout: one exp per non-maximal
  // action and one log, by sampling from the unnormalised weights exp(logit −
  // max).
  const int stride = state_dim_ + 1;
  double max_logit = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < num_actions_; ++a) {
    const double* w = theta_.data() + a * stride;
    double logit = w[state_dim_];
    for (int i = 0; i < state_dim_; ++i) logit += w[i] * state[i];
    logits_[a] = logit;
    max_logit = std::max(max_logit, logit);
  }
  double total = 0;
  for (int a = 0; a < num_actions_; ++a) {
    const double weight =
        logits_[a] == max_logit ? 1.0 : std::exp(logits_[a] - max_logit);
    probabilities_[a] = weight;
    total += weight;
  }
  const double threshold = rng.Uniform() * total;
  double cumulative = 0;
  int chosen = num_actions_ - 1;
  for (int a = 0; a + 1 < num_actions_; ++a) {
    cumulative += probabilities_[a];
    if (threshold < cumulative) {
      chosen = a;
      break;
    }
  }
  action[0] = chosen;
  return logits_[chosen] - max_logit - std::log(total);
}

double LinearSoftmaxPolicy::LogProb(std::span<const double> state,
                                    std::span<const double> action) const {
  const double lse = Probabilities(state, probabilities_);
  return logits_[static_cast<int>(action[0])] - lse;
}

double LinearSoftmaxPolicy::LogProbGradient(std::span<const double> state,
                                            std::span<const double> action,
                                            std::span<double> grad) const {
  const double lse = Probabilities(state, probabilities_);
  const int chosen = static_cast<int>(action[0]);
  const int stride = state_dim_ + 1;
  // ∂ log π(a|s)/∂(w_b, b_b) = (1[a = b] − π(b|s)) · (s, 1).
  for (int b = 0; b < num_actions_; ++b) {
    const double coefficient = (b == chosen ? 1.0 : 0.0) - probabilities_[b];
    double* g = grad.data() + b * stride;
    for (int i = 0; i < state_dim_; ++i) g[i] = coefficient * state[i];
    g[state_dim_] = coefficient;
  }
  return logits_[chosen] - lse;
}

void LinearSoftmaxPolicy::AllActionLogProbs(std::span<const double> state,
                                            std::span<double> log_probs) const {
  REMPS_DCHECK(static_cast<int>(log_probs.size()) == num_actions_);
  const double lse = Probabilities(state, probabilities_);
  for (int a = 0; a < num_actions_; ++a) log_probs[a] = logits_[a] - lse;
}

void LinearSoftmaxPolicy::AccumulateScore(std::span<const double> state,
                                          std::span<const double> log_probs,
                                          std::span<const double> coefficients,
                                          std::span<double> grad) const {
  double total = 0;
  for (int a = 0; a < num_actions_; ++a) total += coefficients[a];
  const int stride = state_dim_ + 1;
  for (int b = 0; b < num_actions_; ++b) {
    const double c = coefficients[b] - total * std::exp(log_probs[b]);
    if (c == 0) continue;
    double* block = grad.data() + b * stride;
    for (int i = 0; i < state_dim_; ++i) block[i] += c * state[i];
    block[state_dim_] += c;
  }
}

std::unique_ptr<Policy> LinearSoftmaxPolicy::Clone() const {
  return std::unique_ptr<Policy>(new LinearSoftmaxPolicy(*this));
}

}  // namespace remps
