// The one-parameter chain policy of thesis §5.1: π(a0|s) = θ, π(a1|s) = 1 − θ
// in every state, θ ∈ [0, 1]. At θ = 0 or 1 one action has probability zero:
// its log-probability is -inf and its gradient is reported as zero.

#ifndef REMPS_COMMON_POLICY_CHAIN_POLICY_H_
#define REMPS_COMMON_POLICY_CHAIN_POLICY_H_

#include "common/policy/policy.h"

namespace remps {

class ChainPolicy final : public Policy {
 public:
  // Fails if theta is outside [0, 1] or not finite.
  static Result<std::unique_ptr<ChainPolicy>> Create(int state_dim,
                                                     double theta);

  std::string name() const override { return "chain"; }
  int state_dim() const override { return state_dim_; }
  int action_dim() const override { return 1; }
  int num_params() const override { return 1; }
  std::span<const double> params() const override { return {&theta_, 1}; }
  ParameterBounds bounds() const override { return {{0.0}, {1.0}}; }
  Status SetParams(std::span<const double> theta) override;

  double Sample(std::span<const double> state, Rng& rng,
                std::span<double> action) const override;
  double LogProb(std::span<const double> state,
                 std::span<const double> action) const override;
  double LogProbGradient(std::span<const double> state,
                         std::span<const double> action,
                         std::span<double> grad) const override;
  std::unique_ptr<Policy> Clone() const override;

 private:
  ChainPolicy(int state_dim, double theta)
      : state_dim_(state_dim), theta_(theta) {}

  int state_dim_;
  double theta_;
};

}  // namespace remps

#endif  // REMPS_COMMON_POLICY_CHAIN_POLICY_H_
