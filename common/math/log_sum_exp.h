// Numerically stable log Σ exp(x_i): the largest term is factored out, so the
// result is finite for any finite input, however large or small its entries.

#ifndef REMPS_COMMON_MATH_LOG_SUM_EXP_H_
#define REMPS_COMMON_MATH_LOG_SUM_EXP_H_

#include <span>

namespace remps {

// Returns -inf for an empty input.
double LogSumExp(std::span<const double> x);

// Writes softmax(x) into `probabilities` (same size as x) and returns
// LogSumExp(x).
double Softmax(std::span<const double> x, std::span<double> probabilities);

// The two-term softmax over n pairs at once, with one exp and one log per pair
// on Eigen's vectorised functions: lse[j] = log(e^{x_j} + e^{y_j}),
// weight_x[j] = e^{x_j − lse[j]} and weight_y[j] = e^{y_j − lse[j]}. Where
// max(x_j, y_j) is not finite, lse[j] is that max and both weights are 0, as
// Softmax() does. All spans have n values; the outputs may not alias the
// inputs.
void PairSoftmax(std::span<const double> x, std::span<const double> y,
                 std::span<double> lse, std::span<double> weight_x,
                 std::span<double> weight_y);

}  // namespace remps

#endif  // REMPS_COMMON_MATH_LOG_SUM_EXP_H_
