#include "common/math/bounded_minimizer.h"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <stdexcept>

namespace remps {
namespace {

struct Context {
  const Objective* objective;
  nlopt::opt* opt = nullptr;
  int evaluations = 0;
  bool non_finite = false;
  std::vector<double> bad_point;
};

double Trampoline(unsigned n, const double* x, double* grad, void* data) {
  auto* context = static_cast<Context*>(data);
  ++context->evaluations;
  const double value = (*context->objective)(
      std::span<const double>(x, n),
      grad ? std::span<double>(grad, n) : std::span<double>());
  bool finite = std::isfinite(value);
  for (unsigned i = 0; grad && i < n; ++i)
    finite = finite && std::isfinite(grad[i]);
  if (!finite) {
    context->non_finite = true;
    context->bad_point.assign(x, x + n);
    // Exceptions must not cross NLopt's C code: ask it to stop instead.
    context->opt->force_stop();
    return 0.0;
  }
  return value;
}

StopReason ReasonOf(nlopt::result result) {
  switch (result) {
    case nlopt::SUCCESS:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
      return StopReason::kConverged;
    case nlopt::MAXEVAL_REACHED:
      return StopReason::kEvaluationLimit;
    default:
      return StopReason::kOther;
  }
}

std::string Describe(nlopt::result result) {
  switch (result) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stop value reached";
    case nlopt::FTOL_REACHED:
      return "converged (f tolerance)";
    case nlopt::XTOL_REACHED:
      return "converged (x tolerance)";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation limit reached";
    case nlopt::MAXTIME_REACHED:
      return "time limit reached";
    default:
      return "nlopt result " + std::to_string(static_cast<int>(result));
  }
}

std::string PointString(const std::vector<double>& x) {
  std::string out = "(";
  for (size_t i = 0; i < x.size() && i < 6; ++i) {
    out += (i ? ", " : "") + std::to_string(x[i]);
  }
  return out + (x.size() > 6 ? ", …)" : ")");
}

// True if no coordinate can decrease f to first order without leaving the box,
// within a tolerance relative to the size of f.
bool IsStationary(const Objective& objective, const std::vector<double>& x,
                  const std::vector<double>& low,
                  const std::vector<double>& high) {
  std::vector<double> grad(x.size());
  const double value = objective(x, grad);
  const double tolerance = 1e-5 * std::max(1.0, std::abs(value));
  for (size_t i = 0; i < x.size(); ++i) {
    const bool blocked =
        (grad[i] > 0 && x[i] <= low[i]) || (grad[i] < 0 && x[i] >= high[i]);
    if (!blocked && std::abs(grad[i]) > tolerance) return false;
  }
  return std::isfinite(value);
}

Result<MinimizerResult> MinimizeInBox(const Objective& objective,
                                      std::vector<double> x0,
                                      const std::vector<double>& low,
                                      const std::vector<double>& high,
                                      const MinimizerOptions& options);

// The changes of variables of MinimizerOptions (sigmoid_for_finite_bounds,
// scale).
constexpr double kMaxLogit = 30.0;

double Sigmoid(double u) { return 1.0 / (1.0 + std::exp(-u)); }

// Minimises over y with x = T(y / c): T the sigmoid map on coordinates with two
// finite bounds (when asked) and the identity elsewhere, c the per-coordinate
// scale.
Result<MinimizerResult> MinimizeTransformed(const Objective& objective,
                                            const std::vector<double>& x0,
                                            const std::vector<double>& low,
                                            const std::vector<double>& high,
                                            const MinimizerOptions& options) {
  const size_t n = x0.size();
  std::vector<bool> mapped(n, false);
  std::vector<double> u0(x0), u_low(low), u_high(high), scale(n, 1.0);
  for (size_t i = 0; i < n; ++i) {
    mapped[i] = options.sigmoid_for_finite_bounds && std::isfinite(low[i]) &&
                std::isfinite(high[i]) && high[i] > low[i];
    double dx_du = 1.0;
    if (mapped[i]) {
      const double fraction =
          std::clamp((x0[i] - low[i]) / (high[i] - low[i]), 1e-13, 1 - 1e-13);
      u0[i] = std::clamp(std::log(fraction / (1 - fraction)), -kMaxLogit,
                         kMaxLogit);
      u_low[i] = -kMaxLogit;
      u_high[i] = kMaxLogit;
      const double s = Sigmoid(u0[i]);
      dx_du = (high[i] - low[i]) * s * (1 - s);
    }
    if (i < options.scale.size() && options.scale[i] > 0 &&
        std::isfinite(options.scale[i])) {
      scale[i] = options.scale[i] * dx_du;
    } else {
      scale[i] = 0;  // no information: set below
    }
  }
  // Coordinates without curvature information (or with almost none: a parameter
  // the data barely determine) get the largest scale's millionth, never a
  // degenerate one.
  const double largest = *std::max_element(scale.begin(), scale.end());
  for (size_t i = 0; i < n; ++i) {
    scale[i] = largest > 0 ? std::max(scale[i], 1e-6 * largest) : 1.0;
    u0[i] *= scale[i];
    u_low[i] *= scale[i];
    u_high[i] *= scale[i];
  }
  const auto to_x = [&](std::span<const double> y, std::vector<double>& x) {
    for (size_t i = 0; i < n; ++i) {
      const double u = y[i] / scale[i];
      x[i] = mapped[i] ? std::clamp(low[i] + (high[i] - low[i]) * Sigmoid(u),
                                    low[i], high[i])
                       : std::clamp(u, low[i], high[i]);
    }
  };
  std::vector<double> x(n);
  const Objective in_y = [&](std::span<const double> y,
                             std::span<double> grad) {
    to_x(y, x);
    const double value = objective(x, grad);
    for (size_t i = 0; i < grad.size(); ++i) {
      double dx_dy = 1.0 / scale[i];
      if (mapped[i]) {
        const double s = Sigmoid(y[i] / scale[i]);
        dx_dy *= (high[i] - low[i]) * s * (1 - s);
      }
      grad[i] *= dx_dy;
    }
    return value;
  };
  MinimizerOptions plain = options;
  plain.sigmoid_for_finite_bounds = false;
  plain.scale.clear();
  REMPS_ASSIGN_OR_RETURN(MinimizerResult result,
                         MinimizeInBox(in_y, u0, u_low, u_high, plain));
  to_x(result.x, x);
  result.x = x;
  return result;
}

}  // namespace

Result<MinimizerResult> MinimizeBounded(const Objective& objective,
                                        std::vector<double> x0,
                                        const std::vector<double>& low,
                                        const std::vector<double>& high,
                                        const MinimizerOptions& options) {
  if (x0.empty() || x0.size() != low.size() || x0.size() != high.size()) {
    return InvalidArgumentError(
        "minimiser needs a non-empty x0 and bounds of its size");
  }
  for (size_t i = 0; i < x0.size(); ++i) {
    if (!std::isfinite(x0[i]) || x0[i] < low[i] || x0[i] > high[i]) {
      return InvalidArgumentError(
          "minimiser start x0[" + std::to_string(i) +
          "] = " + std::to_string(x0[i]) + " is not finite or outside [" +
          std::to_string(low[i]) + ", " + std::to_string(high[i]) + "]");
    }
  }
  // A start that is already stationary (often: a parameter pinned at its bound
  // by a gradient pointing outward) is the answer; the changes of variables
  // below degenerate there.
  if (IsStationary(objective, x0, low, high)) {
    return MinimizerResult{.x = x0,
                           .value = objective(x0, {}),
                           .evaluations = 2,
                           .stop = StopReason::kStartStationary,
                           .description = "start is stationary"};
  }
  if (options.sigmoid_for_finite_bounds || !options.scale.empty()) {
    Result<MinimizerResult> transformed =
        MinimizeTransformed(objective, x0, low, high, options);
    if (transformed || transformed.error().code() != ErrorCode::kNumerical)
      return transformed;
    // Fall back to the plain box, where L-BFGS sees the original coordinates.
    Result<MinimizerResult> plain =
        MinimizeInBox(objective, std::move(x0), low, high, options);
    if (plain) plain->description += " (after the transformed search failed)";
    return plain;
  }
  return MinimizeInBox(objective, std::move(x0), low, high, options);
}

namespace {

Result<MinimizerResult> MinimizeInBox(const Objective& objective,
                                      std::vector<double> x0,
                                      const std::vector<double>& low,
                                      const std::vector<double>& high,
                                      const MinimizerOptions& options) {
  Context context{.objective = &objective};
  MinimizerResult result;
  // L-BFGS's line search can fail where the curvature changes fast (a
  // probability parameter next to its bound); restarting from the best point,
  // with a fresh Hessian approximation, usually gets through.
  constexpr int kMaxRestarts = 5;
  for (int attempt = 0;; ++attempt) {
    try {
      nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(x0.size()));
      context.opt = &opt;
      opt.set_lower_bounds(low);
      opt.set_upper_bounds(high);
      opt.set_min_objective(Trampoline, &context);
      opt.set_xtol_rel(options.relative_x_tolerance);
      opt.set_ftol_rel(options.relative_f_tolerance);
      opt.set_maxeval(
          std::max(1, options.max_evaluations - context.evaluations));
      const nlopt::result stopped = opt.optimize(x0, result.value);
      result.stop = ReasonOf(stopped);
      result.description = Describe(stopped);
      break;
    } catch (const nlopt::roundoff_limited&) {
      result.stop = StopReason::kRoundOff;
      result.description = "converged (round-off limited)";
      break;
    } catch (const nlopt::forced_stop&) {
      if (context.non_finite) {
        return MakeError(
            ErrorCode::kNumerical,
            "objective is not finite at " + PointString(context.bad_point));
      }
      return MakeError(ErrorCode::kInternal, "nlopt stopped the search");
    } catch (const std::invalid_argument& e) {
      return MakeError(ErrorCode::kInternal,
                       std::string("nlopt rejected its input: ") + e.what());
    } catch (const std::bad_alloc&) {
      return MakeError(ErrorCode::kInternal, "nlopt ran out of memory");
    } catch (const std::runtime_error& e) {
      // A generic failure: its line search made no more progress. That happens
      // at an optimum whose f tolerance is below round-off (accept it if
      // stationary) and in badly conditioned regions (restart).
      if (IsStationary(objective, x0, low, high)) {
        result.stop = StopReason::kRoundOff;
        result.description = "converged (line search stopped at round-off)";
        break;
      }
      if (attempt == kMaxRestarts ||
          context.evaluations >= options.max_evaluations) {
        return MakeError(ErrorCode::kNumerical,
                         std::string("nlopt failed: ") + e.what() + " after " +
                             std::to_string(attempt) +
                             " restarts, away from a stationary point " +
                             PointString(x0));
      }
    }
  }
  // After round-off, x0 holds the best point found; recompute its value.
  if (result.stop == StopReason::kRoundOff) {
    result.value = objective(x0, {});
  }
  result.x = std::move(x0);
  result.evaluations = context.evaluations;
  return result;
}

}  // namespace
}  // namespace remps
