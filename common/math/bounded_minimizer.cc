#include "common/math/bounded_minimizer.h"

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
      std::span<const double>(x, n), grad ? std::span<double>(grad, n) : std::span<double>());
  bool finite = std::isfinite(value);
  for (unsigned i = 0; grad && i < n; ++i) finite = finite && std::isfinite(grad[i]);
  if (!finite) {
    context->non_finite = true;
    context->bad_point.assign(x, x + n);
    // Exceptions must not cross NLopt's C code: ask it to stop instead.
    context->opt->force_stop();
    return 0.0;
  }
  return value;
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

// True if no coordinate can decrease f to first order without leaving the box, within
// a tolerance relative to the size of f.
bool IsStationary(const Objective& objective, const std::vector<double>& x,
                  const std::vector<double>& low, const std::vector<double>& high) {
  std::vector<double> grad(x.size());
  const double value = objective(x, grad);
  const double tolerance = 1e-5 * std::max(1.0, std::abs(value));
  for (size_t i = 0; i < x.size(); ++i) {
    const bool blocked = (grad[i] > 0 && x[i] <= low[i]) || (grad[i] < 0 && x[i] >= high[i]);
    if (!blocked && std::abs(grad[i]) > tolerance) return false;
  }
  return std::isfinite(value);
}

}  // namespace

Result<MinimizerResult> MinimizeBounded(const Objective& objective,
                                        std::vector<double> x0,
                                        const std::vector<double>& low,
                                        const std::vector<double>& high,
                                        const MinimizerOptions& options) {
  if (x0.empty() || x0.size() != low.size() || x0.size() != high.size()) {
    return InvalidArgumentError("minimiser needs a non-empty x0 and bounds of its size");
  }
  for (size_t i = 0; i < x0.size(); ++i) {
    if (!std::isfinite(x0[i]) || x0[i] < low[i] || x0[i] > high[i]) {
      return InvalidArgumentError("minimiser start x0[" + std::to_string(i) + "] = " +
                                  std::to_string(x0[i]) + " is not finite or outside [" +
                                  std::to_string(low[i]) + ", " +
                                  std::to_string(high[i]) + "]");
    }
  }
  Context context{.objective = &objective};
  MinimizerResult result;
  try {
    nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(x0.size()));
    context.opt = &opt;
    opt.set_lower_bounds(low);
    opt.set_upper_bounds(high);
    opt.set_min_objective(Trampoline, &context);
    opt.set_xtol_rel(options.relative_x_tolerance);
    opt.set_ftol_rel(options.relative_f_tolerance);
    opt.set_maxeval(options.max_evaluations);
    result.status = Describe(opt.optimize(x0, result.value));
  } catch (const nlopt::roundoff_limited&) {
    result.status = "converged (round-off limited)";
  } catch (const nlopt::forced_stop&) {
    // Reported below from the context.
    if (context.non_finite) {
      return MakeError(ErrorCode::kNumerical, "objective is not finite at " +
                                                  PointString(context.bad_point));
    }
    return MakeError(ErrorCode::kInternal, "nlopt stopped the search");
  } catch (const std::invalid_argument& e) {
    return MakeError(ErrorCode::kInternal, std::string("nlopt rejected its input: ") +
                                               e.what());
  } catch (const std::bad_alloc&) {
    return MakeError(ErrorCode::kInternal, "nlopt ran out of memory");
  } catch (const std::runtime_error& e) {
    // L-BFGS reports a generic failure when its line search can make no more progress,
    // which happens at an optimum whose f tolerance is below round-off. Accept the best
    // point if it is stationary (projected gradient small), otherwise report.
    if (!IsStationary(objective, x0, low, high)) {
      return MakeError(ErrorCode::kNumerical, std::string("nlopt failed: ") + e.what() +
                                                  " away from a stationary point " +
                                                  PointString(x0));
    }
    result.status = "converged (line search stopped at round-off)";
  }
  // After round-off, x0 holds the best point found; recompute its value.
  if (result.status.find("round-off") != std::string::npos) {
    result.value = objective(x0, {});
  }
  result.x = std::move(x0);
  result.evaluations = context.evaluations;
  return result;
}

}  // namespace remps
