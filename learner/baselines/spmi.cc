#include "learner/baselines/spmi.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "learner/algorithm/finite_tools.h"

namespace remps {
namespace {

// The terms of the bound for one candidate target pair.
struct BoundTerms {
  double advantage_policy = 0, advantage_model = 0;
  double d_inf_policy = 0, d_exp_policy = 0, d_inf_model = 0, d_exp_model = 0;
  double delta_q = 0;
};

double Bound(const BoundTerms& t, double gamma, bool sup, double alpha,
             double beta) {
  const double de_pi = sup ? t.d_inf_policy : t.d_exp_policy;
  const double de_p = sup ? t.d_inf_model : t.d_exp_model;
  const double dissimilarity =
      alpha * alpha * t.d_inf_policy * de_pi +
      alpha * beta * (t.d_inf_policy * de_p + t.d_inf_model * de_pi) +
      gamma * beta * beta * t.d_inf_model * de_p;
  const double c = gamma * t.delta_q / (2 * (1 - gamma) * (1 - gamma));
  return (alpha * t.advantage_policy + beta * t.advantage_model) / (1 - gamma) -
         c * dissimilarity;
}

// Maximises the concave quadratic B over the allowed part of [0, 1]² by
// comparing its maxima on the edges, at the corners and in the interior.
std::pair<double, double> MaximiseBound(const BoundTerms& t, double gamma,
                                        bool sup, bool allow_policy,
                                        bool allow_model) {
  const double de_pi = sup ? t.d_inf_policy : t.d_exp_policy;
  const double de_p = sup ? t.d_inf_model : t.d_exp_model;
  const double c = gamma * t.delta_q / (2 * (1 - gamma) * (1 - gamma));
  const double a11 = t.d_inf_policy * de_pi;
  const double a12 = t.d_inf_policy * de_p + t.d_inf_model * de_pi;
  const double a22 = gamma * t.d_inf_model * de_p;
  const double ga = t.advantage_policy / (1 - gamma),
               gb = t.advantage_model / (1 - gamma);
  // Best α for a fixed β (and the converse), clamped to [0, 1].
  const auto best_alpha = [&](double beta) {
    if (c * a11 <= 0) return ga - c * a12 * beta > 0 ? 1.0 : 0.0;
    return std::clamp((ga - c * a12 * beta) / (2 * c * a11), 0.0, 1.0);
  };
  const auto best_beta = [&](double alpha) {
    if (c * a22 <= 0) return gb - c * a12 * alpha > 0 ? 1.0 : 0.0;
    return std::clamp((gb - c * a12 * alpha) / (2 * c * a22), 0.0, 1.0);
  };
  std::vector<std::pair<double, double>> candidates = {{0, 0}};
  if (allow_policy) candidates.push_back({best_alpha(0), 0});
  if (allow_model) candidates.push_back({0, best_beta(0)});
  if (allow_policy && allow_model) {
    candidates.push_back({1, best_beta(1)});
    candidates.push_back({best_alpha(1), 1});
    const double det = 4 * c * c * a11 * a22 - c * c * a12 * a12;
    if (det > 0) {
      const double alpha = (2 * c * a22 * ga - c * a12 * gb) / det;
      const double beta = (2 * c * a11 * gb - c * a12 * ga) / det;
      if (alpha >= 0 && alpha <= 1 && beta >= 0 && beta <= 1)
        candidates.push_back({alpha, beta});
    }
  }
  std::pair<double, double> best = {0, 0};
  double best_value = 0;
  for (const auto& [alpha, beta] : candidates) {
    const double value = Bound(t, gamma, sup, alpha, beta);
    if (value > best_value) {
      best_value = value;
      best = {alpha, beta};
    }
  }
  return best;
}

double L1(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<1>();
}

}  // namespace

Result<double> DiscountedPerformance(const FiniteCmdp& cmdp,
                                     const TabularPolicy& policy,
                                     double gamma) {
  REMPS_ASSIGN_OR_RETURN(const DiscountedValues values,
                         EvaluatePolicy(cmdp, policy, gamma));
  return cmdp.initial.dot(values.v);
}

Result<std::unique_ptr<SpmiAlgorithm>> SpmiAlgorithm::Create(
    const SpmiOptions& options, std::unique_ptr<Policy> policy,
    FiniteCmdpFamily family, EnvSpec spec) {
  if (!(options.discount > 0 && options.discount < 1)) {
    return InvalidArgumentError("spmi: discount must be in (0, 1)");
  }
  const ParameterBounds bounds = policy->bounds();
  const ConfigurationSpace c =
      spec.configuration_space;  // a copy: spec is moved below
  if (policy->num_params() != 1 || c.dim() != 1 ||
      !std::isfinite(bounds.low[0]) || !std::isfinite(bounds.high[0]) ||
      !std::isfinite(c.low[0]) || !std::isfinite(c.high[0])) {
    return InvalidArgumentError(
        "spmi needs a one-parameter policy and a one-parameter model with "
        "finite bounds "
        "(the chain); got " +
        std::to_string(policy->num_params()) + " and " +
        std::to_string(c.dim()) + " parameters");
  }
  auto algorithm = std::unique_ptr<SpmiAlgorithm>(new SpmiAlgorithm(
      options, std::move(policy), std::move(family), std::move(spec)));
  // Affinity: the tables at the midpoint are the averages of the corner tables.
  auto table_at = [&](double theta) -> Result<TabularPolicy> {
    REMPS_RETURN_IF_ERROR(
        algorithm->policy_->SetParams(std::vector<double>{theta}));
    return TabularPolicyOf(*algorithm->policy_, algorithm->spec_);
  };
  REMPS_ASSIGN_OR_RETURN(const TabularPolicy lo, table_at(bounds.low[0]));
  REMPS_ASSIGN_OR_RETURN(const TabularPolicy hi, table_at(bounds.high[0]));
  REMPS_ASSIGN_OR_RETURN(const TabularPolicy mid,
                         table_at(0.5 * (bounds.low[0] + bounds.high[0])));
  const std::vector<double> w_lo{c.low[0]}, w_hi{c.high[0]},
      w_mid{0.5 * (c.low[0] + c.high[0])};
  const FiniteCmdp m_lo = algorithm->family_(w_lo),
                   m_hi = algorithm->family_(w_hi),
                   m_mid = algorithm->family_(w_mid);
  bool affine = (mid - 0.5 * (lo + hi)).cwiseAbs().maxCoeff() < 1e-12;
  for (int a = 0; a < m_mid.num_actions; ++a) {
    affine = affine && (m_mid.transition[a] -
                        0.5 * (m_lo.transition[a] + m_hi.transition[a]))
                               .cwiseAbs()
                               .maxCoeff() < 1e-12;
  }
  if (!affine) {
    return InvalidArgumentError(
        "spmi needs a policy and a model affine in theta and omega");
  }
  return algorithm;
}

SpmiAlgorithm::SpmiAlgorithm(const SpmiOptions& options,
                             std::unique_ptr<Policy> policy,
                             FiniteCmdpFamily family, EnvSpec spec)
    : options_(options),
      policy_(std::move(policy)),
      family_(std::move(family)),
      spec_(std::move(spec)) {}

std::string SpmiAlgorithm::name() const {
  switch (options_.variant) {
    case SpmiVariant::kSpmi:
      return "spmi";
    case SpmiVariant::kSpmiSup:
      return "spmi-sup";
    case SpmiVariant::kSpmiAlt:
      return "spmi-alt";
    case SpmiVariant::kSpiSmi:
      return "spi-smi";
    case SpmiVariant::kSmiSpi:
      return "smi-spi";
  }
  return "spmi";
}

Result<SpmiStep> SpmiAlgorithm::BoundStep(double theta, double omega,
                                          bool allow_policy, bool allow_model) {
  const double gamma = options_.discount;
  const ParameterBounds pb = policy_->bounds();
  const ConfigurationSpace& c = spec_.configuration_space;
  REMPS_RETURN_IF_ERROR(policy_->SetParams(std::vector<double>{theta}));
  REMPS_ASSIGN_OR_RETURN(const TabularPolicy pi,
                         TabularPolicyOf(*policy_, spec_));
  const FiniteCmdp model = family_(std::vector<double>{omega});
  REMPS_ASSIGN_OR_RETURN(const DiscountedValues values,
                         EvaluatePolicy(model, pi, gamma));
  REMPS_ASSIGN_OR_RETURN(const Eigen::VectorXd d,
                         DiscountedStateDistribution(model, pi, gamma));
  const int S = model.num_states, A = model.num_actions;
  BoundTerms terms;
  terms.delta_q = values.q.maxCoeff() - values.q.minCoeff();

  // Policy target: the corner with the largest 𝔸 = E_{s~d} Σ_a π̄(a|s) (q −
  // v)(s, a).
  double theta_target = theta;
  terms.advantage_policy = -1e300;
  for (const double corner : {pb.low[0], pb.high[0]}) {
    REMPS_RETURN_IF_ERROR(policy_->SetParams(std::vector<double>{corner}));
    REMPS_ASSIGN_OR_RETURN(const TabularPolicy target,
                           TabularPolicyOf(*policy_, spec_));
    double advantage = 0, d_inf = 0, d_exp = 0;
    for (int s = 0; s < S; ++s) {
      for (int a = 0; a < A; ++a)
        advantage += d(s) * target(s, a) * (values.q(s, a) - values.v(s));
      const double l1 = L1(target.row(s).transpose(), pi.row(s).transpose());
      d_inf = std::max(d_inf, l1);
      d_exp += d(s) * l1;
    }
    if (advantage > terms.advantage_policy) {
      terms.advantage_policy = advantage;
      terms.d_inf_policy = d_inf;
      terms.d_exp_policy = d_exp;
      theta_target = corner;
    }
  }
  // Model target: the corner with the largest 𝔸 = E_{(s,a)~δ} Σ_s' P̄ (u − q).
  double omega_target = omega;
  terms.advantage_model = -1e300;
  for (const double corner : {c.low[0], c.high[0]}) {
    const FiniteCmdp target = family_(std::vector<double>{corner});
    double advantage = 0, d_inf = 0, d_exp = 0;
    for (int s = 0; s < S; ++s) {
      for (int a = 0; a < A; ++a) {
        const double delta = d(s) * pi(s, a);
        for (int s2 = 0; s2 < S; ++s2) {
          advantage += delta * target.transition[a](s, s2) *
                       (values.u[a](s, s2) - values.q(s, a));
        }
        const double l1 = L1(target.transition[a].row(s).transpose(),
                             model.transition[a].row(s).transpose());
        d_inf = std::max(d_inf, l1);
        d_exp += delta * l1;
      }
    }
    if (advantage > terms.advantage_model) {
      terms.advantage_model = advantage;
      terms.d_inf_model = d_inf;
      terms.d_exp_model = d_exp;
      omega_target = corner;
    }
  }
  const bool sup = options_.variant == SpmiVariant::kSpmiSup;
  const auto [alpha, beta] =
      MaximiseBound(terms, gamma, sup, allow_policy, allow_model);
  SpmiStep step{.alpha = alpha,
                .beta = beta,
                .bound = Bound(terms, gamma, sup, alpha, beta),
                .theta = {alpha * theta_target + (1 - alpha) * theta},
                .omega = {beta * omega_target + (1 - beta) * omega}};
  step.theta[0] = std::clamp(step.theta[0], pb.low[0], pb.high[0]);
  step.omega[0] = std::clamp(step.omega[0], c.low[0], c.high[0]);
  return step;
}

Result<IterationResult> SpmiAlgorithm::Step(const IterationContext& context) {
  if (context.theta.size() != 1 || context.omega.size() != 1) {
    return InvalidArgumentError(
        "spmi: theta and omega must have one value each");
  }
  const auto start = std::chrono::steady_clock::now();
  bool allow_policy = true, allow_model = true;
  switch (options_.variant) {
    case SpmiVariant::kSpmi:
    case SpmiVariant::kSpmiSup:
      break;
    case SpmiVariant::kSpmiAlt:
      allow_policy = context.iteration % 2 == 0;
      allow_model = !allow_policy;
      break;
    case SpmiVariant::kSpiSmi:
      allow_policy = !second_phase_;
      allow_model = second_phase_;
      break;
    case SpmiVariant::kSmiSpi:
      allow_model = !second_phase_;
      allow_policy = second_phase_;
      break;
  }
  REMPS_ASSIGN_OR_RETURN(
      SpmiStep step,
      BoundStep(context.theta[0], context.omega[0], allow_policy, allow_model));
  const bool sequential = options_.variant == SpmiVariant::kSpiSmi ||
                          options_.variant == SpmiVariant::kSmiSpi;
  // The first phase ends when its steps no longer move the parameters (they
  // shrink geometrically as the bound's advantage vanishes, so a zero bound is
  // never reached).
  const double moved = std::abs(step.theta[0] - context.theta[0]) +
                       std::abs(step.omega[0] - context.omega[0]);
  if (sequential && !second_phase_ && (step.bound <= 1e-12 || moved < 1e-9)) {
    second_phase_ = true;
  }
  IterationResult result;
  result.theta = step.theta;
  result.omega = step.omega;
  result.optimisation_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  result.description = name() + ": alpha " + std::to_string(step.alpha) + ", beta " +
                  std::to_string(step.beta) + ", bound " +
                  std::to_string(step.bound);
  return result;
}

void SpmiAlgorithm::SaveState(state::Checkpoint& checkpoint) const {
  checkpoint.set_spmi_second_phase(second_phase_);
}

Status SpmiAlgorithm::RestoreState(const state::Checkpoint& checkpoint) {
  second_phase_ = checkpoint.spmi_second_phase();
  return OkStatus();
}

}  // namespace remps
