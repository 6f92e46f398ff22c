#include "common/model/cartpole_model.h"

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <vector>

namespace remps {
namespace {

// log N(s'; base + f v, Σ) = constant − ½ (e0 − 2 f e1 + f² e2), with d = s' −
// base, e0 = dᵀΣ⁻¹d, e1 = dᵀΣ⁻¹v, e2 = vᵀΣ⁻¹v.
// Σ = σ_a² v vᵀ + σ_s² I is inverted by Sherman–Morrison: Σ⁻¹ = (I − c v
// vᵀ)/σ_s² with c = σ_a² / (σ_s² + σ_a² |v|²), and log det Σ = d log σ_s² +
// log(1 + σ_a²|v|²/σ_s²).
struct Quadratic {
  double constant, e0, e1, e2;
};

Quadratic ForceQuadratic(const CartPoleParams& params,
                         std::span<const double> s,
                         std::span<const double> s_next) {
  const CartPoleState state{s[0], s[1], s[2], s[3]};
  const CartPoleForceResponse response = CartPoleStepResponse(state);
  const double var_s = params.state_noise_std * params.state_noise_std;
  const double var_a = params.action_noise_std * params.action_noise_std;
  double d_sq = 0, d_dot_v = 0, v_sq = 0;
  for (int i = 0; i < kCartPoleStateDim; ++i) {
    const double v = response.sensitivity[i];
    const double d = s_next[i] - response.base[i];
    d_sq += d * d;
    d_dot_v += d * v;
    v_sq += v * v;
  }
  const double c = var_a / (var_s + var_a * v_sq);
  const double shrink = 1.0 - c * v_sq;  // = σ_s² / (σ_s² + σ_a²|v|²)
  const double log_det =
      kCartPoleStateDim * std::log(var_s) + std::log1p(var_a * v_sq / var_s);
  return {.constant = -0.5 * (log_det + kCartPoleStateDim *
                                            std::log(2 * std::numbers::pi)),
          .e0 = (d_sq - c * d_dot_v * d_dot_v) / var_s,
          .e1 = d_dot_v * shrink / var_s,
          .e2 = v_sq * shrink / var_s};
}

// The log-density at force sign·ω and, into grad_omega[0], its derivative in ω:
// ∂μ/∂ω = sign · v and ∂ log N/∂μ = Σ⁻¹ (s' − μ) give sign · (e1 − f e2).
double QuadraticLogDensity(const Quadratic& q, double sign, double omega,
                           std::span<double> grad_omega) {
  const double force = sign * omega;
  grad_omega[0] = sign * (q.e1 - force * q.e2);
  return q.constant - 0.5 * (q.e0 - 2 * force * q.e1 + force * force * q.e2);
}

// The quadratics stored as four arrays, so that a block evaluates with
// vector arithmetic.
class PreparedCartPole final : public PreparedTransitions {
 public:
  PreparedCartPole(const CartPoleParams& params, std::span<const double> states,
                   std::span<const double> next_states, size_t n)
      : constant_(n), e0_(n), e1_(n), e2_(n) {
    for (size_t i = 0; i < n; ++i) {
      const Quadratic q =
          ForceQuadratic(params, states.subspan(i * kCartPoleStateDim, 4),
                         next_states.subspan(i * kCartPoleStateDim, 4));
      constant_[i] = q.constant;
      e0_[i] = q.e0;
      e1_[i] = q.e1;
      e2_[i] = q.e2;
    }
  }

  double LogDensityGradient(size_t i, std::span<const double> a,
                            std::span<const double> omega,
                            std::span<double> grad_omega) const override {
    const double sign = CartPoleForceSign(static_cast<int>(a[0]));
    return QuadraticLogDensity({constant_[i], e0_[i], e1_[i], e2_[i]}, sign,
                               omega[0], grad_omega);
  }

  void LogDensityGradientBlock(size_t first, const SampleColumns& actions,
                               std::span<const double> omega,
                               std::span<double> log_density,
                               std::span<double> grad_omega) const override {
    const size_t n = log_density.size();
    // CartPoleForceSign: action 1 pushes right (+1), every other left (−1).
    // A plain loop, which the compiler vectorises (Eigen 3.4's select()
    // would run scalar).
    const double* __restrict a = actions.column(0);
    const double* __restrict c = constant_.data() + first;
    const double* __restrict q0 = e0_.data() + first;
    const double* __restrict q1 = e1_.data() + first;
    const double* __restrict q2 = e2_.data() + first;
    double* __restrict out = log_density.data();
    double* __restrict grad = grad_omega.data();
    const double w = omega[0];
    for (size_t j = 0; j < n; ++j) {
      const double sign = a[j] == 1.0 ? 1.0 : -1.0;
      const double force = sign * w;
      grad[j] = sign * (q1[j] - force * q2[j]);
      out[j] = c[j] - 0.5 * (q0[j] - 2 * force * q1[j] + force * force * q2[j]);
    }
  }

 private:
  AlignedVector constant_, e0_, e1_, e2_;
};

}  // namespace

std::unique_ptr<PreparedTransitions> CartPoleTransitionModel::Prepare(
    std::span<const double> states, std::span<const double> next_states,
    size_t n) const {
  return std::make_unique<PreparedCartPole>(params_, states, next_states, n);
}

Result<CartPoleTransitionModel> CartPoleTransitionModel::Create(
    const CartPoleParams& params) {
  REMPS_RETURN_IF_ERROR(params.Validate());
  if (!(params.state_noise_std > 0)) {
    return InvalidArgumentError(
        "the exact cart-pole model needs state_noise_std > 0 (the density is "
        "singular without state noise)");
  }
  return CartPoleTransitionModel(params);
}

double CartPoleTransitionModel::LogDensity(
    std::span<const double> s, std::span<const double> a,
    std::span<const double> s_next, std::span<const double> omega) const {
  double unused = 0;
  return LogDensityGradient(s, a, s_next, omega, {&unused, 1});
}

double CartPoleTransitionModel::LogDensityGradient(
    std::span<const double> s, std::span<const double> a,
    std::span<const double> s_next, std::span<const double> omega,
    std::span<double> grad_omega) const {
  return QuadraticLogDensity(ForceQuadratic(params_, s, s_next),
                             CartPoleForceSign(static_cast<int>(a[0])),
                             omega[0], grad_omega);
}

}  // namespace remps
