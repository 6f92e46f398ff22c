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

}  // namespace remps

#endif  // REMPS_COMMON_MATH_LOG_SUM_EXP_H_
