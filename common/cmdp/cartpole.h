// The configurable cart-pole of thesis §5.2, exactly as pinned down in
// shared/spec/cmdp-reference.md §2.
//
// State (x, ẋ, angle, angular velocity); actions 0 (push left) and 1 (push
// right); ω ∈ [0, 30] is the force magnitude. The applied force is F = ±ω + n_a
// with n_a ~ N(0, 0.1²); the classic dynamics advance by one semi-implicit
// Euler step (velocities first, positions with the new velocities), then N(0,
// (1e-3)²) noise is added to each state component. Reward 10 − F²/20 − 20(1 −
// cos angle'), and 0 on the step that fails (|x| > 2.4 or |angle| > 12°). An
// episode has at most max_steps steps; the last is a time-limit step and pays
// the formula.
//
// Because the step is affine in F, the next state is exactly Gaussian given (s,
// a): see CartPoleForceResponse() and common/model/cartpole_model.h.

#ifndef REMPS_COMMON_CMDP_CARTPOLE_H_
#define REMPS_COMMON_CMDP_CARTPOLE_H_

#include <array>

#include "common/cmdp/conf_mdp.h"

namespace remps {

struct CartPoleParams {
  double action_noise_std = 0.1;
  double state_noise_std = 1e-3;
  int max_steps = 200;

  Status Validate() const;
};

inline constexpr int kCartPoleStateDim = 4;
using CartPoleState = std::array<double, kCartPoleStateDim>;

// Physical constants of the classic cart-pole.
struct CartPolePhysics {
  static constexpr double kGravity = 9.8;
  static constexpr double kCartMass = 1.0;
  static constexpr double kPoleMass = 0.1;
  static constexpr double kTotalMass = kCartMass + kPoleMass;
  static constexpr double kHalfLength = 0.5;
  static constexpr double kPoleMassLength = kPoleMass * kHalfLength;
  static constexpr double kTau = 0.02;
  static constexpr double kXThreshold = 2.4;
  static constexpr double kAngleThreshold =
      12.0 * 2.0 * 3.14159265358979323846 / 360.0;
};

// The step as an affine map of the force: s' = base + F · sensitivity (no state
// noise).
struct CartPoleForceResponse {
  CartPoleState base;         // the noiseless next state with F = 0
  CartPoleState sensitivity;  // v = ∂s'/∂F, which depends on the current angle
};
CartPoleForceResponse CartPoleStepResponse(const CartPoleState& state);
// The same, with sin and cos of the current angle supplied by a caller that has
// them.
CartPoleForceResponse CartPoleStepResponse(const CartPoleState& state,
                                           double sin_angle, double cos_angle);

// The noiseless next state under force F.
CartPoleState CartPoleDeterministicStep(const CartPoleState& state,
                                        double force);

// +1 for action 1 (push right), −1 for action 0.
inline double CartPoleForceSign(int action) { return action == 1 ? 1.0 : -1.0; }

bool CartPoleFailed(const CartPoleState& state);

class CartPoleCmdp final : public ConfMdp {
 public:
  static Result<std::unique_ptr<CartPoleCmdp>> Create(
      const CartPoleParams& params);

  const EnvSpec& spec() const override { return spec_; }
  Status Configure(std::span<const double> omega) override;
  std::span<const double> configuration() const override {
    return {&omega_, 1};
  }
  void Reset(Rng& rng, std::span<double> observation) override;
  StepOutcome Step(std::span<const double> action, Rng& rng,
                   std::span<double> observation) override;
  bool episode_running() const override { return running_; }
  std::unique_ptr<ConfMdp> Clone() const override;

  const CartPoleParams& params() const { return params_; }
  const CartPoleState& state() const { return state_; }
  // Starts an episode from a given state (for tests and model evaluation).
  Status ResetTo(const CartPoleState& state);

 private:
  explicit CartPoleCmdp(const CartPoleParams& params);
  void UpdateAngleCache();

  CartPoleParams params_;
  EnvSpec spec_;
  double omega_ = 8.0;
  CartPoleState state_{};
  // sin and cos of state_[2]: the reward needs the cosine of the new angle and
  // the next step needs both, so each step computes them once.
  double sin_angle_ = 0, cos_angle_ = 1;
  int steps_ = 0;
  bool running_ = false;
};

}  // namespace remps

#endif  // REMPS_COMMON_CMDP_CARTPOLE_H_
