#include "learner/remps/dual.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/math/bounded_minimizer.h"
#include "common/math/sample_columns.h"

namespace remps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// In scaled units (rewards in [-1, 0]) x̃ beyond this puts all weight on the
// best samples to double precision whenever the second-best reward is 1e-6
// below the best.
constexpr double kMaxScaledX = 1e9;

// The per-sample work runs on Eigen's arrays (vectorised exp and log). Every
// array that a vectorised sum reads is aligned storage: Eigen splits a sum
// between vector and scalar code by where the data starts, so unaligned
// arrays would make the result depend on the heap.
using Array = Eigen::Map<Eigen::ArrayXd, Eigen::AlignedMax>;
using ConstArray = Eigen::Map<const Eigen::ArrayXd, Eigen::AlignedMax>;
ConstArray View(const AlignedVector& v) {
  return ConstArray(v.data(), static_cast<Eigen::Index>(v.size()));
}
Array View(AlignedVector& v) {
  return Array(v.data(), static_cast<Eigen::Index>(v.size()));
}

struct Problem {
  const AlignedVector& scaled;    // (r − max) / range, in [−1, 0]
  const AlignedVector& log_base;  // log p_i
  double epsilon;
  double range;
  double regularisation;
};

// Weights q ∝ p exp(x̃ r̃) and h(x̃) = log Σ p exp(x̃ r̃); returns h and writes q.
double Reweight(const Problem& p, double scaled_x, AlignedVector& q) {
  Array weights = View(q);
  weights = View(p.log_base) + scaled_x * View(p.scaled);
  const double max_log = weights.maxCoeff();
  weights = (weights - max_log).exp();
  // Eigen's exp clamps its argument near −709, so the samples far below the
  // best would come out subnormal where std::exp gives 0 (from −745 on):
  // below the smallest normal double a weight is 0.
  for (double& w : q) w = w < std::numeric_limits<double>::min() ? 0.0 : w;
  const double total = weights.sum();
  weights /= total;
  return max_log + std::log(total);
}

// The dual in scaled units as a function of u = log x̃, g̃(x̃) = (ε + h(x̃)) / x̃,
// with the regularisation λ (η² + η⁻²)/range, η = range / x̃. dg̃/du = x̃ dg̃/dx̃.
double ScaledDual(const Problem& p, double u, AlignedVector& q, double* d_du) {
  const double x = std::exp(u);
  const double h = Reweight(p, x, q);
  // h'(x̃) = E_q[r̃]
  const double mean_scaled = (View(q) * View(p.scaled)).sum();
  double value = (p.epsilon + h) / x;
  double d_dx = -(p.epsilon + h) / (x * x) + mean_scaled / x;
  if (p.regularisation > 0) {
    const double eta = p.range / x;
    value += p.regularisation * (eta * eta + 1 / (eta * eta)) / p.range;
    // d/dx̃ of η² + η⁻² with η = range/x̃: (−2η² + 2η⁻²)/x̃.
    d_dx +=
        p.regularisation * (-2 * eta * eta + 2 / (eta * eta)) / (x * p.range);
  }
  if (d_du) *d_du = x * d_dx;
  return value;
}

// Sets s.weights to `q` and fills their statistics, summed over `q` (aligned).
void SetWeights(const AlignedVector& rewards, const AlignedVector& log_base,
                const AlignedVector& q, DualSolution& s) {
  std::copy(q.begin(), q.end(), s.weights.begin());
  const ConstArray w = View(q), r = View(rewards), lb = View(log_base);
  s.primal = (w * r).sum();
  s.baseline_mean = (lb.exp() * r).sum();
  s.kl = std::max((w > 0).select(w * (w.log() - lb), 0.0).sum(), 0.0);
  s.effective_sample_size = 1 / w.square().sum();
}

Status ValidateInput(std::span<const double> rewards,
                     std::span<const double> base, const DualOptions& options) {
  if (rewards.empty())
    return InvalidArgumentError("dual: the sample set is empty");
  if (!(std::isfinite(options.epsilon) && options.epsilon > 0)) {
    return InvalidArgumentError("dual: epsilon must be finite and > 0, got " +
                                std::to_string(options.epsilon));
  }
  if (!(std::isfinite(options.regularisation) && options.regularisation >= 0)) {
    return InvalidArgumentError("dual: regularisation must be finite and >= 0");
  }
  for (size_t i = 0; i < rewards.size(); ++i) {
    if (!std::isfinite(rewards[i])) {
      return InvalidArgumentError("dual: reward " + std::to_string(i) +
                                  " is not finite");
    }
  }
  if (base.empty()) return OkStatus();
  if (base.size() != rewards.size()) {
    return InvalidArgumentError("dual: " + std::to_string(base.size()) +
                                " base probabilities for " +
                                std::to_string(rewards.size()) + " rewards");
  }
  double total = 0;
  for (double p : base) {
    if (!(std::isfinite(p) && p >= 0)) {
      return InvalidArgumentError(
          "dual: base probabilities must be finite and >= 0");
    }
    total += p;
  }
  if (std::abs(total - 1) > 1e-9) {
    return InvalidArgumentError("dual: base probabilities sum to " +
                                std::to_string(total) + ", not 1");
  }
  return OkStatus();
}

// log p_i: the given base probabilities, or uniform.
AlignedVector LogBase(size_t n, std::span<const double> base) {
  AlignedVector log_base(n, -std::log(static_cast<double>(n)));
  if (!base.empty()) {
    View(log_base) = Eigen::Map<const Eigen::ArrayXd>(
                         base.data(), static_cast<Eigen::Index>(n))
                         .log();
  }
  return log_base;
}

// The cases below fill `solution`, whose weights SolveDual sized first: the
// order of these large allocations decides whether glibc serves them from
// memory already mapped or maps (and page-faults) fresh memory every
// iteration, which costs the warm-started dual more than its arithmetic.

// Constant rewards: nothing to prefer, the weights stay at the base.
DualSolution ConstantRewardSolution(const AlignedVector& rewards,
                                    const AlignedVector& log_base, double r_max,
                                    AlignedVector& q, DualSolution solution) {
  View(q) = View(log_base).exp();
  solution.eta = kInf;
  solution.x = 0;
  solution.description =
      "constant rewards: weights left at the sampling distribution";
  SetWeights(rewards, log_base, q, solution);
  solution.dual_value = r_max;
  return solution;
}

// ε beyond the largest reachable KL: the constraint cannot bind, the optimum
// is η → 0 with all weight on the best samples.
DualSolution GreedySolution(const AlignedVector& rewards,
                            const AlignedVector& log_base, double r_max,
                            double best_mass, double max_reachable_kl,
                            AlignedVector& q, DualSolution solution) {
  for (size_t i = 0; i < rewards.size(); ++i)
    q[i] = rewards[i] == r_max ? std::exp(log_base[i]) / best_mass : 0;
  solution.eta = 0;
  solution.x = kInf;
  solution.description = "epsilon exceeds the largest reachable KL (" +
                         std::to_string(max_reachable_kl) +
                         "): all weight on the best samples";
  SetWeights(rewards, log_base, q, solution);
  solution.dual_value = r_max;
  return solution;
}

// Minimises the scaled dual over u = log x in [log min_x, log kMaxScaledX].
Result<DualSolution> MinimiseDual(const Problem& problem,
                                  const AlignedVector& rewards, double r_max,
                                  const DualOptions& options,
                                  DualSolution solution, AlignedVector& q) {
  const double range = problem.range;
  const double low_u = std::log(std::max(options.min_x * range, 1e-300));
  const double high_u = std::log(kMaxScaledX);
  const double start_x =
      options.initial_x > 0 ? options.initial_x * range : 1.0;
  const double start_u = std::clamp(std::log(start_x), low_u, high_u);
  const Objective objective = [&](std::span<const double> u,
                                  std::span<double> grad) {
    double d_du = 0;
    const double value =
        ScaledDual(problem, u[0], q, grad.empty() ? nullptr : &d_du);
    if (!grad.empty()) grad[0] = d_du;
    return value;
  };
  REMPS_ASSIGN_OR_RETURN(
      const MinimizerResult minimum,
      MinimizeBounded(objective, {start_u}, {low_u}, {high_u},
                      {.relative_x_tolerance = 1e-12,
                       .relative_f_tolerance = 1e-15,
                       .max_evaluations = 200}));
  const double scaled_x = std::exp(minimum.x[0]);
  Reweight(problem, scaled_x, q);
  solution.x = scaled_x / range;
  solution.eta = range / scaled_x;
  solution.evaluations = minimum.evaluations;
  solution.description = minimum.description;
  if (minimum.x[0] <= low_u)
    solution.description += " (at the lower bound of 1/eta)";
  if (minimum.x[0] >= high_u)
    solution.description += " (at the upper bound of 1/eta)";
  SetWeights(rewards, problem.log_base, q, solution);
  solution.dual_value = minimum.value * range + r_max;
  return solution;
}

}  // namespace

Result<DualSolution> SolveDual(std::span<const double> reward_span,
                               std::span<const double> base_probabilities,
                               const DualOptions& options) {
  REMPS_RETURN_IF_ERROR(
      ValidateInput(reward_span, base_probabilities, options));
  const size_t n = reward_span.size();
  const AlignedVector rewards(reward_span.begin(), reward_span.end());
  const AlignedVector log_base = LogBase(n, base_probabilities);
  // Only samples with positive base probability take part in the range.
  double r_max = -kInf, r_min = kInf;
  for (size_t i = 0; i < n; ++i) {
    if (log_base[i] == -kInf) continue;
    r_max = std::max(r_max, rewards[i]);
    r_min = std::min(r_min, rewards[i]);
  }
  DualSolution solution;
  solution.weights.resize(n);
  AlignedVector q(n);
  const double range = r_max - r_min;
  if (!(range > 0))
    return ConstantRewardSolution(rewards, log_base, r_max, q,
                                  std::move(solution));
  AlignedVector scaled(n);
  View(scaled) = (View(rewards) - r_max) / range;
  double best_mass = 0;  // p-mass of the samples at the maximum reward
  for (size_t i = 0; i < n; ++i)
    if (rewards[i] == r_max) best_mass += std::exp(log_base[i]);
  const double max_reachable_kl = -std::log(best_mass);
  if (options.epsilon >= max_reachable_kl && options.regularisation == 0) {
    return GreedySolution(rewards, log_base, r_max, best_mass, max_reachable_kl,
                          q, std::move(solution));
  }
  const Problem problem{scaled, log_base, options.epsilon, range,
                        options.regularisation};
  return MinimiseDual(problem, rewards, r_max, options, std::move(solution), q);
}

}  // namespace remps
