// The exact transition model of the configurable cart-pole
// (common/cmdp/cartpole.h).
//
// The step is affine in the force F = ±ω + n_a, so given (s, a) the next state
// is Gaussian with mean base(s) ± ω·v(s) and covariance σ_a² v vᵀ + σ_s² I,
// where v = ∂s'/∂F. The density uses Sherman–Morrison, so it costs O(dim) per
// sample and needs no matrix factorisation. Requires σ_s > 0 (otherwise the
// density is singular).

#ifndef REMPS_COMMON_MODEL_CARTPOLE_MODEL_H_
#define REMPS_COMMON_MODEL_CARTPOLE_MODEL_H_

#include "common/cmdp/cartpole.h"
#include "common/model/transition_model.h"

namespace remps {

class CartPoleTransitionModel final : public TransitionModel {
 public:
  // Fails if the parameters are invalid or state_noise_std is zero.
  static Result<CartPoleTransitionModel> Create(const CartPoleParams& params);

  int state_dim() const override { return kCartPoleStateDim; }
  int action_dim() const override { return 1; }
  int configuration_dim() const override { return 1; }

  double LogDensity(std::span<const double> s, std::span<const double> a,
                    std::span<const double> s_next,
                    std::span<const double> omega) const override;
  double LogDensityGradient(std::span<const double> s,
                            std::span<const double> a,
                            std::span<const double> s_next,
                            std::span<const double> omega,
                            std::span<double> grad_omega) const override;

  // Precomputes, per sample, the three inner products that make log P_ω a
  // quadratic in the force ±ω, so that an evaluation costs a few flops (no
  // trigonometry).
  std::unique_ptr<PreparedTransitions> Prepare(
      std::span<const double> states, std::span<const double> next_states,
      size_t n) const override;

 private:
  explicit CartPoleTransitionModel(const CartPoleParams& params)
      : params_(params) {}

  CartPoleParams params_;
};

}  // namespace remps

#endif  // REMPS_COMMON_MODEL_CARTPOLE_MODEL_H_
