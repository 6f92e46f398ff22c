#include "common/math/log_sum_exp.h"

#include <Eigen/Core>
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

void PairSoftmax(std::span<const double> x, std::span<const double> y,
                 std::span<double> lse, std::span<double> weight_x,
                 std::span<double> weight_y) {
  using Map = Eigen::Map<Eigen::ArrayXd>;
  using ConstMap = Eigen::Map<const Eigen::ArrayXd>;
  const Eigen::Index n = static_cast<Eigen::Index>(x.size());
  const ConstMap a(x.data(), n), b(y.data(), n);
  Map out(lse.data(), n), wa(weight_x.data(), n), wb(weight_y.data(), n);
  // With d = y − x and e = e^{−|d|} ≤ 1: lse = max + log(1 + e), and the
  // larger term's weight is 1/(1 + e), the smaller's e/(1 + e). log(1 + e)
  // instead of log1p(e), which Eigen does not vectorise, errs by at most an
  // ulp of 1 where e is below 1e-16.
  const Eigen::ArrayXd d = b - a;
  wb = (-d.abs()).exp();  // e, for now
  const Eigen::ArrayXd max = a.max(b);
  out = max + (1.0 + wb).log();
  wa = 1.0 / (1.0 + wb);  // the larger term's weight, for now
  // Branch-free, so that the compiler vectorises it: which term is larger is
  // a coin flip for the sampler's actions.
  const double* __restrict diff = d.data();
  double* __restrict px = weight_x.data();
  double* __restrict py = weight_y.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    const double larger = px[j], smaller = py[j] * px[j];
    const bool y_larger = diff[j] >= 0;
    px[j] = y_larger ? smaller : larger;
    py[j] = y_larger ? larger : smaller;
  }
  if (max.isFinite().all()) return;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (std::isfinite(max[j])) continue;
    out[j] = max[j];
    wa[j] = wb[j] = 0;
  }
}

}  // namespace remps
