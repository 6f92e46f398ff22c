// The two-state configurable chain of thesis §5.1, exactly as pinned down in
// shared/spec/cmdp-reference.md §1.
//
// States s0, s1 (observed one-hot); actions a0 "forward", a1 "backward"; ω ∈
// [0, 1] is the probability that a0 fails (flips to a1); a1 fails with
// probability k·ω (k = 0.5). An effective a1 moves to s0 and pays 2; an
// effective a0 moves s0 → s1 paying 0, or stays in s1 paying 10 if a0 was
// chosen and 8 if a1 was chosen and slipped. Episodes start in s0 and last
// exactly `episode_length` steps.
//
// The variant `k_only_in_s1` uses P(fail | s0, a1) = ω; it appears in one
// thesis figure and is never the default.

#ifndef REMPS_COMMON_CMDP_CHAIN_H_
#define REMPS_COMMON_CMDP_CHAIN_H_

#include <array>

#include "common/cmdp/conf_mdp.h"
#include "common/cmdp/finite_cmdp.h"

namespace remps {

struct ChainParams {
  double slip_ratio_k = 0.5;
  int episode_length = 500;
  bool k_only_in_s1 = false;

  Status Validate() const;
};

inline constexpr int kChainStates = 2;
inline constexpr int kChainActions = 2;

// Probability that the chosen action fails in state s under ω.
double ChainSlipProbability(const ChainParams& params, int state, int action,
                            double omega);
// ∂/∂ω of ChainSlipProbability.
double ChainSlipProbabilityDerivative(const ChainParams& params, int state,
                                      int action);
// P_ω(s'|s, a) for the chosen action a.
double ChainTransitionProbability(const ChainParams& params, int state,
                                  int action, int next_state, double omega);
// R(s, a, s') for the chosen action a.
double ChainReward(int state, int action, int next_state);

// The chain as a table for one ω. Precondition: params valid, ω ∈ [0, 1].
FiniteCmdp ChainFiniteCmdp(const ChainParams& params, double omega);
// π_θ as a table: π(a0|s) = θ in both states.
TabularPolicy ChainPolicyTable(double theta);
// The closed form J(θ, ω) = 2(1 − q) + q(10A + 8B) with A = θ(1 − ω), B = (1 −
// θ)kω, q = A + B (the default chain only: P(→ s1 | s) must not depend on s).
double ChainAverageRewardClosedForm(double theta, double omega, double k);

class ChainCmdp final : public ConfMdp {
 public:
  static Result<std::unique_ptr<ChainCmdp>> Create(const ChainParams& params);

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

  const ChainParams& params() const { return params_; }
  int state() const { return state_; }

 private:
  explicit ChainCmdp(const ChainParams& params);

  ChainParams params_;
  EnvSpec spec_;
  double omega_ = 0.8;
  int state_ = 0;
  int steps_ = 0;
  bool running_ = false;
};

}  // namespace remps

#endif  // REMPS_COMMON_CMDP_CHAIN_H_
