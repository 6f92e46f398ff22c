// Box-constrained minimisation of a smooth function with an analytic gradient,
// by NLopt's L-BFGS (LD_LBFGS). This file is the one place where NLopt's
// results and exceptions become remps Errors.
//
// The objective writes f(x) and, when `grad` is non-empty, ∇f(x). A non-finite
// value stops the search with a kNumerical error naming the point; L-BFGS
// stopping on round-off is reported as a success (the best point found is
// returned), since it usually means the optimum was reached to machine
// precision.

#ifndef REMPS_COMMON_MATH_BOUNDED_MINIMIZER_H_
#define REMPS_COMMON_MATH_BOUNDED_MINIMIZER_H_

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"

namespace remps {

using Objective =
    std::function<double(std::span<const double> x, std::span<double> grad)>;

struct MinimizerOptions {
  double relative_x_tolerance = 1e-10;
  double relative_f_tolerance = 1e-12;
  int max_evaluations = 500;
  // Optimise coordinates with two finite bounds through x = low + (high −
  // low)·σ(u): the problem becomes unconstrained in u, which keeps L-BFGS well
  // conditioned where the objective steepens toward a bound (a probability next
  // to 0 or 1).
  bool sigmoid_for_finite_bounds = false;
  // Optional per-coordinate curvature scale (e.g. √ of the Fisher information's
  // diagonal at x0): the search runs in coordinates where the objective's
  // curvature is about one, which L-BFGS converges in far fewer evaluations.
  // Empty: unscaled.
  std::vector<double> scale;
};

// Why the search stopped (every one a success: failures are errors).
enum class StopReason {
  kStartStationary,  // x0 was already stationary
  kConverged,        // a tolerance was met (or NLopt said success)
  kRoundOff,         // progress stopped at round-off; x is the best point
  kEvaluationLimit,  // max_evaluations reached
  kOther,            // another NLopt stop (stop value, time limit)
};

struct MinimizerResult {
  std::vector<double> x;
  double value = 0;
  int evaluations = 0;
  StopReason stop = StopReason::kConverged;
  std::string description;  // the reason for stopping, in words
};

// Minimises `objective` from x0 within [low, high] (±inf allowed). Fails if the
// sizes differ, x0 is outside the box or not finite, or the objective becomes
// non-finite.
Result<MinimizerResult> MinimizeBounded(const Objective& objective,
                                        std::vector<double> x0,
                                        const std::vector<double>& low,
                                        const std::vector<double>& high,
                                        const MinimizerOptions& options = {});

}  // namespace remps

#endif  // REMPS_COMMON_MATH_BOUNDED_MINIMIZER_H_
