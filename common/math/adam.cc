#include "common/math/adam.h"

#include <cmath>

#include "common/base/check.h"

namespace remps {

Adam::Adam(int num_params, const AdamOptions& options)
    : options_(options), m_(num_params, 0.0), v_(num_params, 0.0) {}

void Adam::AscentStep(std::span<const double> gradient, std::span<double> x) {
  REMPS_CHECK(gradient.size() == m_.size() && x.size() == m_.size());
  ++steps_;
  const double correction1 =
      1 - std::pow(options_.beta1, static_cast<double>(steps_));
  const double correction2 =
      1 - std::pow(options_.beta2, static_cast<double>(steps_));
  for (size_t i = 0; i < m_.size(); ++i) {
    m_[i] = options_.beta1 * m_[i] + (1 - options_.beta1) * gradient[i];
    v_[i] = options_.beta2 * v_[i] +
            (1 - options_.beta2) * gradient[i] * gradient[i];
    const double m_hat = m_[i] / correction1, v_hat = v_[i] / correction2;
    x[i] +=
        options_.learning_rate * m_hat / (std::sqrt(v_hat) + options_.epsilon);
  }
}

Status Adam::Restore(std::vector<double> first, std::vector<double> second,
                     uint64_t steps) {
  if (first.size() != m_.size() || second.size() != v_.size()) {
    return InvalidArgumentError(
        "adam state has " + std::to_string(first.size()) +
        " moments; expected " + std::to_string(m_.size()));
  }
  for (size_t i = 0; i < first.size(); ++i) {
    if (!std::isfinite(first[i]) || !std::isfinite(second[i]) ||
        second[i] < 0) {
      return InvalidArgumentError("adam state moment " + std::to_string(i) +
                                  " is not finite or negative");
    }
  }
  m_ = std::move(first);
  v_ = std::move(second);
  steps_ = steps;
  return OkStatus();
}

}  // namespace remps
