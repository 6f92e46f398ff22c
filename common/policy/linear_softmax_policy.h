// Linear softmax (Boltzmann) policy over a finite action set:
// π(a|s) ∝ exp(w_aᵀ s + b_a). θ is laid out action by action: w_0, b_0, w_1,
// b_1, … (num_actions × (state_dim + 1) values). θ = 0 is the uniform policy.

#ifndef REMPS_COMMON_POLICY_LINEAR_SOFTMAX_POLICY_H_
#define REMPS_COMMON_POLICY_LINEAR_SOFTMAX_POLICY_H_

#include <vector>

#include "common/policy/policy.h"

namespace remps {

class LinearSoftmaxPolicy final : public Policy {
 public:
  // A zero-initialised (uniform) policy. Fails unless state_dim > 0,
  // num_actions >= 2.
  static Result<std::unique_ptr<LinearSoftmaxPolicy>> Create(int state_dim,
                                                             int num_actions);

  std::string name() const override { return "linear_softmax"; }
  int state_dim() const override { return state_dim_; }
  int action_dim() const override { return 1; }
  int num_actions() const { return num_actions_; }
  int num_params() const override { return static_cast<int>(theta_.size()); }
  std::span<const double> params() const override { return theta_; }
  ParameterBounds bounds() const override;
  Status SetParams(std::span<const double> theta) override;

  double Sample(std::span<const double> state, Rng& rng,
                std::span<double> action) const override;
  double LogProb(std::span<const double> state,
                 std::span<const double> action) const override;
  double LogProbGradient(std::span<const double> state,
                         std::span<const double> action,
                         std::span<double> grad) const override;
  void AllActionLogProbs(std::span<const double> state,
                         std::span<double> log_probs) const override;
  // Σ_a c_a ∇ log π(a|s) = (c − (Σ_a c_a) π) ⊗ (s, 1): O(actions × state_dim).
  void AccumulateScore(std::span<const double> state,
                       std::span<const double> log_probs,
                       std::span<const double> coefficients,
                       std::span<double> grad) const override;
  // Vectorised over the block: logits by one matrix-vector product per
  // action, Eigen's exp/log for the softmax (one of each per sample with two
  // actions).
  void LogProbGradientBlock(const SampleColumns& states,
                            const SampleColumns& actions,
                            std::span<const double> coefficients,
                            std::span<double> log_probs,
                            std::span<double> grad) const override;
  void AllActionLogProbsBlock(const SampleColumns& states,
                              std::span<double> log_probs) const override;
  void AccumulateScoreBlock(const SampleColumns& states,
                            std::span<const double> log_probs,
                            std::span<const double> coefficients,
                            std::span<double> grad) const override;
  void ScoreRowsBlock(const SampleColumns& states,
                      std::span<const double> log_probs,
                      std::span<const double> coefficients,
                      std::span<double> scores) const override;
  std::unique_ptr<Policy> Clone() const override;

  // Writes π(·|s) into probabilities (num_actions values) and returns log Σ
  // exp(logits).
  double Probabilities(std::span<const double> state,
                       std::span<double> probabilities) const;

 private:
  LinearSoftmaxPolicy(int state_dim, int num_actions);
  // Writes c − (Σ_a c_a) π into block_scores_ (n × actions).
  void LogitCoefficients(const SampleColumns& states,
                         std::span<const double> log_probs,
                         std::span<const double> coefficients) const;

  int state_dim_;
  int num_actions_;
  std::vector<double> theta_;
  mutable std::vector<double> logits_;
  mutable std::vector<double> probabilities_;
  // Block scratch, n × actions each.
  mutable AlignedVector block_log_probs_, block_coefficients_, block_scores_;
  // π of the last AllActionLogProbsBlock() and the states it was for, which
  // AccumulateScoreBlock() on the same states reuses instead of
  // exponentiating the log-probabilities again. SetParams() forgets it.
  mutable AlignedVector block_probabilities_;
  mutable const double* probabilities_of_ = nullptr;
  mutable size_t probabilities_n_ = 0;
};

}  // namespace remps

#endif  // REMPS_COMMON_POLICY_LINEAR_SOFTMAX_POLICY_H_
