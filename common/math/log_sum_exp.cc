#include "common/math/log_sum_exp.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/base/check.h"

namespace remps {

double LogSumExp(std::span<const double> x) {
  if (x.empty()) return -std::numeric_limits<double>::infinity();
  const double max = *std::max_element(x.begin(), x.end());
  if (!std::isfinite(max)) return max;
  double sum = 0;
  for (double v : x) sum += std::exp(v - max);
  return max + std::log(sum);
}

double Softmax(std::span<const double> x, std::span<double> probabilities) {
  REMPS_DCHECK(x.size() == probabilities.size());
  const double lse = LogSumExp(x);
  for (size_t i = 0; i < x.size(); ++i) probabilities[i] = std::exp(x[i] - lse);
  return lse;
}

}  // namespace remps
