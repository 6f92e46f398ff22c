// ProjectStationary (declared in projection.h): the projection of the
// stationary distribution for finite CMDPs with a known model. Samples enter
// only through their total weight per (s, a, s') cell, so each objective
// evaluation costs O(S²A·(p + k)) whatever the number of samples.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/math/bounded_minimizer.h"
#include "learner/remps/projection.h"

namespace remps {
namespace {

constexpr double kBoundMargin = 1e-9;

struct FiniteTables {
  int num_states, num_actions, num_theta, num_omega;
  std::vector<double> weight;  // W[s][a][s'] flattened
  double At(int s, int a, int next) const {
    return weight[(s * num_actions + a) * num_states + next];
  }
};

Result<FiniteTables> Aggregate(const ProjectionInput& in) {
  const EnvSpec& spec = *in.spec;
  if (!spec.observation_space.is_finite() ||
      spec.action_space.kind() != Space::Kind::kDiscrete) {
    return InvalidArgumentError(
        "stationary projection needs finite states and actions; " + spec.name +
        " has " + spec.observation_space.DebugString() + " states");
  }
  FiniteTables t{spec.observation_space.num_values(),
                 spec.action_space.num_values(),
                 in.policy->num_params(),
                 in.model->configuration_dim(),
                 {}};
  t.weight.assign(t.num_states * t.num_actions * t.num_states, 0.0);
  const WeightedSamples& s = *in.samples;
  for (size_t i = 0; i < s.size(); ++i) {
    REMPS_RETURN_IF_ERROR(
        spec.observation_space.Validate(s.state(i), "sample state"));
    REMPS_RETURN_IF_ERROR(
        spec.observation_space.Validate(s.next_state(i), "sample next state"));
    REMPS_RETURN_IF_ERROR(
        spec.action_space.Validate(s.action(i), "sample action"));
    const int state = spec.observation_space.IndexOf(s.state(i));
    const int next = spec.observation_space.IndexOf(s.next_state(i));
    const int action = spec.action_space.IndexOf(s.action(i));
    t.weight[(state * t.num_actions + action) * t.num_states + next] +=
        s.weight(i);
  }
  return t;
}

// Log-likelihood Σ W log(μ(s) π(a|s) P(s'|s,a)) and its gradient at z = (θ, ω).
class StationaryObjective {
 public:
  StationaryObjective(const ProjectionInput& in, const FiniteTables& t)
      : in_(in), t_(t), policy_(in.policy->Clone()) {}

  // Returns the loss (negative log-likelihood + L2); sets `error` on a failure.
  double operator()(std::span<const double> z, std::span<double> grad) {
    const int p = t_.num_theta, k = t_.num_omega, S = t_.num_states,
              A = t_.num_actions;
    const int n = p + k;
    const auto theta = z.first(p);
    const auto omega = z.subspan(p, k);
    if (!policy_->SetParams(theta)) return NAN;
    std::vector<double> state(in_.spec->observation_space.dim()),
        next(in_.spec->observation_space.dim()), action(1), g_theta(p),
        g_omega(k);
    // π(a|s), ∂π/∂θ; P(s'|s,a), ∂P/∂ω; and the kernel K with ∂K/∂z.
    Eigen::MatrixXd pi(S, A);
    std::vector<Eigen::MatrixXd> d_log_pi(S, Eigen::MatrixXd(A, p));
    std::vector<Eigen::MatrixXd> d_kernel(n, Eigen::MatrixXd::Zero(S, S));
    Eigen::MatrixXd kernel = Eigen::MatrixXd::Zero(S, S);
    double loss = 0;
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(n);
    for (int s = 0; s < S; ++s) {
      in_.spec->observation_space.ElementAt(s, state);
      for (int a = 0; a < A; ++a) {
        action[0] = a;
        pi(s, a) = std::exp(policy_->LogProbGradient(state, action, g_theta));
        d_log_pi[s].row(a) = Eigen::Map<Eigen::RowVectorXd>(g_theta.data(), p);
      }
    }
    for (int s = 0; s < S; ++s) {
      in_.spec->observation_space.ElementAt(s, state);
      for (int a = 0; a < A; ++a) {
        action[0] = a;
        for (int s2 = 0; s2 < S; ++s2) {
          in_.spec->observation_space.ElementAt(s2, next);
          const double log_p = in_.model->LogDensityGradient(
              state, action, next, omega, g_omega);
          const double prob = std::exp(log_p);
          kernel(s, s2) += pi(s, a) * prob;
          for (int j = 0; j < p; ++j) {
            d_kernel[j](s, s2) += pi(s, a) * d_log_pi[s](a, j) * prob;
          }
          for (int j = 0; j < k; ++j)
            d_kernel[p + j](s, s2) += pi(s, a) * prob * g_omega[j];
          const double w = t_.At(s, a, s2);
          if (w == 0) continue;
          loss -= w * (std::log(pi(s, a)) + log_p);
          for (int j = 0; j < p; ++j) gradient[j] -= w * d_log_pi[s](a, j);
          for (int j = 0; j < k; ++j) gradient[p + j] -= w * g_omega[j];
        }
      }
    }
    // μᵀ(K − I) = 0, 1ᵀμ = 1; and for each z_j: [(I − K)ᵀ; 1ᵀ] ∂μ = [∂Kᵀ μ; 0].
    Eigen::MatrixXd system(S + 1, S);
    system.topRows(S) = Eigen::MatrixXd::Identity(S, S) - kernel.transpose();
    system.row(S).setOnes();
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(system);
    if (qr.rank() < S) return NAN;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(S + 1);
    rhs(S) = 1;
    const Eigen::VectorXd mu = qr.solve(rhs);
    Eigen::VectorXd state_weight = Eigen::VectorXd::Zero(S);
    for (int s = 0; s < S; ++s) {
      for (int a = 0; a < A; ++a) {
        for (int s2 = 0; s2 < S; ++s2) state_weight(s) += t_.At(s, a, s2);
      }
      if (state_weight(s) > 0) loss -= state_weight(s) * std::log(mu(s));
    }
    for (int j = 0; j < n && !grad.empty(); ++j) {
      rhs.head(S) = d_kernel[j].transpose() * mu;
      rhs(S) = 0;
      const Eigen::VectorXd d_mu = qr.solve(rhs);
      for (int s = 0; s < S; ++s) {
        if (state_weight(s) > 0)
          gradient[j] -= state_weight(s) * d_mu(s) / mu(s);
      }
    }
    for (int j = 0; j < p; ++j) {
      loss += in_.policy_l2 * theta[j] * theta[j];
      gradient[j] += 2 * in_.policy_l2 * theta[j];
    }
    for (size_t j = 0; j < grad.size(); ++j) grad[j] = gradient[j];
    return loss;
  }

 private:
  const ProjectionInput& in_;
  const FiniteTables& t_;
  std::unique_ptr<Policy> policy_;
};

}  // namespace

Result<double> StationaryLoss(const ProjectionInput& in,
                              std::span<const double> z,
                              std::span<double> grad) {
  if (!in.samples || !in.policy || !in.model || !in.spec) {
    return InvalidArgumentError(
        "projection: samples, policy, model and spec are required");
  }
  REMPS_ASSIGN_OR_RETURN(const FiniteTables tables, Aggregate(in));
  if (static_cast<int>(z.size()) != tables.num_theta + tables.num_omega) {
    return InvalidArgumentError("stationary loss: z has the wrong size");
  }
  StationaryObjective objective(in, tables);
  return objective(z, grad);
}

Result<ProjectionResult> ProjectStationary(const ProjectionInput& in) {
  if (!in.samples || !in.policy || !in.model || !in.spec) {
    return InvalidArgumentError(
        "projection: samples, policy, model and spec are required");
  }
  REMPS_RETURN_IF_ERROR(in.spec->configuration_space.Validate(in.omega));
  REMPS_ASSIGN_OR_RETURN(const FiniteTables tables, Aggregate(in));
  StationaryObjective objective(in, tables);
  std::vector<double> z, low, high;
  const ParameterBounds bounds = in.policy->bounds();
  const auto theta = in.policy->params();
  z.assign(theta.begin(), theta.end());
  low = bounds.low;
  high = bounds.high;
  const ConfigurationSpace& c = in.spec->configuration_space;
  z.insert(z.end(), in.omega.begin(), in.omega.end());
  low.insert(low.end(), c.low.begin(), c.low.end());
  high.insert(high.end(), c.high.begin(), c.high.end());
  for (size_t i = 0; i < z.size(); ++i) {
    const double range = high[i] - low[i];
    if (std::isfinite(range)) {
      low[i] += kBoundMargin * range;
      high[i] -= kBoundMargin * range;
    }
    z[i] = std::clamp(z[i], low[i], high[i]);
  }
  double l2_start = 0;
  for (int j = 0; j < tables.num_theta; ++j)
    l2_start += in.policy_l2 * z[j] * z[j];
  ProjectionResult result;
  result.initial_objective = -(objective(z, {}) - l2_start);
  REMPS_ASSIGN_OR_RETURN(const MinimizerResult minimum,
                         MinimizeBounded(std::ref(objective), z, low, high,
                                         {.relative_x_tolerance = 1e-10,
                                          .relative_f_tolerance = 1e-14,
                                          .max_evaluations = in.max_evaluations,
                                          .sigmoid_for_finite_bounds = true}));
  double l2_end = 0;
  for (int j = 0; j < tables.num_theta; ++j) {
    l2_end += in.policy_l2 * minimum.x[j] * minimum.x[j];
  }
  result.final_objective = -(minimum.value - l2_end);
  result.theta.assign(minimum.x.begin(), minimum.x.begin() + tables.num_theta);
  result.omega.assign(minimum.x.begin() + tables.num_theta, minimum.x.end());
  result.evaluations = minimum.evaluations;
  result.description = minimum.description;
  return result;
}

}  // namespace remps
