#include "common/policy/policy.h"

#include <cmath>
#include <vector>

namespace remps {

void Policy::AllActionLogProbs(std::span<const double> state,
                               std::span<double> log_probs) const {
  double action = 0;
  for (size_t a = 0; a < log_probs.size(); ++a) {
    action = static_cast<double>(a);
    log_probs[a] = LogProb(state, {&action, 1});
  }
}

void Policy::AccumulateScore(std::span<const double> state,
                             std::span<const double> /*log_probs*/,
                             std::span<const double> coefficients,
                             std::span<double> grad) const {
  std::vector<double> score(grad.size());
  double action = 0;
  for (size_t a = 0; a < coefficients.size(); ++a) {
    if (coefficients[a] == 0) continue;
    action = static_cast<double>(a);
    LogProbGradient(state, {&action, 1}, score);
    for (size_t j = 0; j < grad.size(); ++j)
      grad[j] += coefficients[a] * score[j];
  }
}

namespace {

// Sample j of a block as one contiguous vector.
void Gather(const SampleColumns& columns, size_t j, std::vector<double>& out) {
  out.resize(columns.dim);
  for (int k = 0; k < columns.dim; ++k) out[k] = columns(j, k);
}

}  // namespace

void Policy::LogProbGradientBlock(const SampleColumns& states,
                                  const SampleColumns& actions,
                                  std::span<const double> coefficients,
                                  std::span<double> log_probs,
                                  std::span<double> grad) const {
  std::vector<double> score(grad.size()), state, action;
  for (size_t j = 0; j < states.n; ++j) {
    Gather(states, j, state);
    Gather(actions, j, action);
    if (coefficients[j] == 0) {
      log_probs[j] = LogProb(state, action);
      continue;
    }
    log_probs[j] = LogProbGradient(state, action, score);
    for (size_t k = 0; k < grad.size(); ++k)
      grad[k] += coefficients[j] * score[k];
  }
}

void Policy::AllActionLogProbsBlock(const SampleColumns& states,
                                    std::span<double> log_probs) const {
  const size_t n = states.n;
  if (n == 0) return;
  const size_t num_actions = log_probs.size() / n;
  std::vector<double> one(num_actions), state;
  for (size_t j = 0; j < n; ++j) {
    Gather(states, j, state);
    AllActionLogProbs(state, one);
    for (size_t a = 0; a < num_actions; ++a) log_probs[a * n + j] = one[a];
  }
}

void Policy::AccumulateScoreBlock(const SampleColumns& states,
                                  std::span<const double> log_probs,
                                  std::span<const double> coefficients,
                                  std::span<double> grad) const {
  const size_t n = states.n;
  if (n == 0) return;
  const size_t num_actions = log_probs.size() / n;
  std::vector<double> one_log_probs(num_actions), one_coefficients(num_actions),
      state;
  for (size_t j = 0; j < n; ++j) {
    for (size_t a = 0; a < num_actions; ++a) {
      one_log_probs[a] = log_probs[a * n + j];
      one_coefficients[a] = coefficients[a * n + j];
    }
    Gather(states, j, state);
    AccumulateScore(state, one_log_probs, one_coefficients, grad);
  }
}

void Policy::ScoreRowsBlock(const SampleColumns& states,
                            std::span<const double> log_probs,
                            std::span<const double> coefficients,
                            std::span<double> scores) const {
  const size_t n = states.n;
  if (n == 0) return;
  const size_t num_actions = log_probs.size() / n;
  const size_t p = scores.size() / n;
  std::vector<double> one_log_probs(num_actions), one_coefficients(num_actions),
      state, row(p);
  for (size_t j = 0; j < n; ++j) {
    for (size_t a = 0; a < num_actions; ++a) {
      one_log_probs[a] = log_probs[a * n + j];
      one_coefficients[a] = coefficients[a * n + j];
    }
    Gather(states, j, state);
    std::fill(row.begin(), row.end(), 0.0);
    AccumulateScore(state, one_log_probs, one_coefficients, row);
    for (size_t k = 0; k < p; ++k) scores[k * n + j] = row[k];
  }
}

Status ValidateParams(std::span<const double> theta,
                      const ParameterBounds& bounds) {
  if (theta.size() != bounds.low.size()) {
    return InvalidArgumentError("theta has " + std::to_string(theta.size()) +
                                " values; this policy has " +
                                std::to_string(bounds.low.size()) +
                                " parameters");
  }
  for (size_t i = 0; i < theta.size(); ++i) {
    if (!std::isfinite(theta[i])) {
      return InvalidArgumentError("theta[" + std::to_string(i) +
                                  "] is not finite");
    }
    if (theta[i] < bounds.low[i] || theta[i] > bounds.high[i]) {
      return OutOfRangeError("theta[" + std::to_string(i) +
                             "] = " + std::to_string(theta[i]) +
                             " is outside [" + std::to_string(bounds.low[i]) +
                             ", " + std::to_string(bounds.high[i]) + "]");
    }
  }
  return OkStatus();
}

}  // namespace remps
