#include "common/math/log_sum_exp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/base/check.h"

namespace remps {

namespace {

// exp(d) for d ≤ 0, skipping the call where the result is 1 or underflows:
// libm's underflow path (errno, flags) is slow, and projections hit it for
// every sample.
inline double ExpOfNonPositive(double d) {
  if (d == 0) return 1.0;
  return d < -745.0 ? 0.0 : std::exp(d);
}

}  // namespace

double LogSumExp(std::span<const double> x) {
  if (x.empty()) return -std::numeric_limits<double>::infinity();
  const double max = *std::max_element(x.begin(), x.end());
  if (!std::isfinite(max)) return max;
  double sum = 0;
  for (double v : x) sum += ExpOfNonPositive(v - max);
  return max + std::log(sum);
}

double Softmax(std::span<const double> x, std::span<double> probabilities) {
  REMPS_DCHECK(x.size() == probabilities.size());
  const size_t n = x.size();
  if (n == 0) return -std::numeric_limits<double>::infinity();
  double max = x[0];
  for (size_t i = 1; i < n; ++i) max = std::max(max, x[i]);
  if (!std::isfinite(max)) {
    for (double& p : probabilities) p = 0;
    return max;
  }
  double sum = 0;
  for (size_t i = 0; i < n; ++i)
    sum += probabilities[i] = ExpOfNonPositive(x[i] - max);
  const double inverse = 1.0 / sum;
  for (size_t i = 0; i < n; ++i) probabilities[i] *= inverse;
  return max + std::log(sum);
}

}  // namespace remps
