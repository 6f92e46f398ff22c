#include "common/cmdp/cartpole.h"

#include <cmath>
#include <limits>

#include "common/base/check.h"

namespace remps {
namespace {

using P = CartPolePhysics;

// Angular and linear accelerations as affine functions of the force:
// accel = accel0 + F · accel_per_force.
struct Accelerations {
  double x0, x_per_force, angle0, angle_per_force;
};

Accelerations ComputeAccelerations(const CartPoleState& s, double sin_a,
                                   double cos_a) {
  const double centripetal = P::kPoleMassLength * s[3] * s[3] * sin_a;
  const double denominator =
      P::kHalfLength *
      (4.0 / 3.0 - P::kPoleMass * cos_a * cos_a / P::kTotalMass);
  // temp = (F + centripetal) / M; angle_acc = (g sin − cos · temp) /
  // denominator; x_acc = temp − ml · angle_acc · cos / M.
  const double temp0 = centripetal / P::kTotalMass;
  const double temp_per_force = 1.0 / P::kTotalMass;
  const double angle0 = (P::kGravity * sin_a - cos_a * temp0) / denominator;
  const double angle_per_force = -cos_a * temp_per_force / denominator;
  const double k = P::kPoleMassLength * cos_a / P::kTotalMass;
  return {.x0 = temp0 - k * angle0,
          .x_per_force = temp_per_force - k * angle_per_force,
          .angle0 = angle0,
          .angle_per_force = angle_per_force};
}

}  // namespace

Status CartPoleParams::Validate() const {
  if (!(action_noise_std >= 0.0) || !std::isfinite(action_noise_std)) {
    return OutOfRangeError("cartpole.action_noise_std must be finite and >= 0");
  }
  if (!(state_noise_std >= 0.0) || !std::isfinite(state_noise_std)) {
    return OutOfRangeError("cartpole.state_noise_std must be finite and >= 0");
  }
  if (max_steps <= 0) {
    return OutOfRangeError("cartpole.max_steps must be positive, got " +
                           std::to_string(max_steps));
  }
  return OkStatus();
}

CartPoleForceResponse CartPoleStepResponse(const CartPoleState& s) {
  return CartPoleStepResponse(s, std::sin(s[2]), std::cos(s[2]));
}

CartPoleForceResponse CartPoleStepResponse(const CartPoleState& s,
                                           double sin_angle, double cos_angle) {
  const Accelerations acc = ComputeAccelerations(s, sin_angle, cos_angle);
  const double tau = P::kTau;
  const double x_dot = s[1] + tau * acc.x0;
  const double angle_dot = s[3] + tau * acc.angle0;
  return {
      .base = {s[0] + tau * x_dot, x_dot, s[2] + tau * angle_dot, angle_dot},
      .sensitivity = {tau * tau * acc.x_per_force, tau * acc.x_per_force,
                      tau * tau * acc.angle_per_force,
                      tau * acc.angle_per_force}};
}

CartPoleState CartPoleDeterministicStep(const CartPoleState& state,
                                        double force) {
  const CartPoleForceResponse response = CartPoleStepResponse(state);
  CartPoleState next;
  for (int i = 0; i < kCartPoleStateDim; ++i) {
    next[i] = response.base[i] + force * response.sensitivity[i];
  }
  return next;
}

bool CartPoleFailed(const CartPoleState& s) {
  return std::abs(s[0]) > P::kXThreshold || std::abs(s[2]) > P::kAngleThreshold;
}

Result<std::unique_ptr<CartPoleCmdp>> CartPoleCmdp::Create(
    const CartPoleParams& params) {
  REMPS_RETURN_IF_ERROR(params.Validate());
  return std::unique_ptr<CartPoleCmdp>(new CartPoleCmdp(params));
}

CartPoleCmdp::CartPoleCmdp(const CartPoleParams& params)
    : params_(params),
      spec_{
          .name = "cartpole",
          .observation_space = Space::Box(
              std::vector<double>(4, -std::numeric_limits<double>::infinity()),
              std::vector<double>(4, std::numeric_limits<double>::infinity())),
          .action_space = Space::Discrete(2),
          .configuration_space = {.names = {"force_magnitude"},
                                  .low = {0.0},
                                  .high = {30.0},
                                  .default_value = {8.0},
                                  .units = {"N"}},
          .max_episode_steps = params.max_steps} {}

Status CartPoleCmdp::Configure(std::span<const double> omega) {
  REMPS_RETURN_IF_ERROR(spec_.configuration_space.Validate(omega));
  omega_ = omega[0];
  return OkStatus();
}

void CartPoleCmdp::Reset(Rng& rng, std::span<double> observation) {
  REMPS_DCHECK(observation.size() == kCartPoleStateDim);
  for (int i = 0; i < kCartPoleStateDim; ++i) {
    state_[i] = -0.05 + 0.1 * rng.Uniform();
    observation[i] = state_[i];
  }
  UpdateAngleCache();
  steps_ = 0;
  running_ = true;
}

void CartPoleCmdp::UpdateAngleCache() {
  sin_angle_ = std::sin(state_[2]);
  cos_angle_ = std::cos(state_[2]);
}

Status CartPoleCmdp::ResetTo(const CartPoleState& state) {
  for (double v : state) {
    if (!std::isfinite(v))
      return InvalidArgumentError("cartpole state is not finite");
  }
  state_ = state;
  UpdateAngleCache();
  steps_ = 0;
  running_ = true;
  return OkStatus();
}

StepOutcome CartPoleCmdp::Step(std::span<const double> action, Rng& rng,
                               std::span<double> observation) {
  REMPS_DCHECK(running_);
  const double force = CartPoleForceSign(static_cast<int>(action[0])) * omega_ +
                       params_.action_noise_std * rng.Normal();
  const CartPoleForceResponse response =
      CartPoleStepResponse(state_, sin_angle_, cos_angle_);
  for (int i = 0; i < kCartPoleStateDim; ++i) {
    state_[i] = response.base[i] + force * response.sensitivity[i] +
                params_.state_noise_std * rng.Normal();
    observation[i] = state_[i];
  }
  UpdateAngleCache();
  ++steps_;
  if (CartPoleFailed(state_)) {
    running_ = false;
    return {.reward = 0.0, .kind = StepKind::kTerminal};
  }
  StepOutcome outcome{.reward = 10.0 - force * force / 20.0 -
                                20.0 * (1.0 - cos_angle_)};
  if (steps_ >= params_.max_steps) {
    running_ = false;
    outcome.kind = StepKind::kTimeLimit;
  }
  return outcome;
}

std::unique_ptr<ConfMdp> CartPoleCmdp::Clone() const {
  return std::unique_ptr<ConfMdp>(new CartPoleCmdp(*this));
}

}  // namespace remps
