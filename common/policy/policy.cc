#include "common/policy/policy.h"

#include <cmath>

namespace remps {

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
