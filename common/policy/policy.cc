#include "common/policy/policy.h"

#include <cmath>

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
