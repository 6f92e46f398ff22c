// Gaussian policy over continuous actions: a ~ N(m_φ(s), diag σ²) with the mean
// m_φ an Mlp (common/math/mlp.h; no hidden layers gives a linear mean) and a
// state-independent log σ. θ = (φ, log σ): the MLP's parameters, then
// action_dim log-stds.
//
// Actions are not clipped here: the environment clips what it executes, and the
// learner needs the log-probability of the action that was actually sampled.

#ifndef REMPS_COMMON_POLICY_GAUSSIAN_POLICY_H_
#define REMPS_COMMON_POLICY_GAUSSIAN_POLICY_H_

#include <vector>

#include "common/math/mlp.h"
#include "common/policy/policy.h"

namespace remps {

struct GaussianPolicyOptions {
  std::vector<int> hidden_widths;  // empty: linear mean
  double initial_log_std = 0.0;
  double initial_weight_scale = 0.0;
  uint64_t init_seed = 0;
};

class GaussianPolicy final : public Policy {
 public:
  static Result<std::unique_ptr<GaussianPolicy>> Create(
      int state_dim, int action_dim, const GaussianPolicyOptions& options);

  std::string name() const override { return "gaussian"; }
  int state_dim() const override { return mean_.input_dim(); }
  int action_dim() const override { return mean_.output_dim(); }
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
  // The mean network on the whole block by matrix products.
  void LogProbGradientBlock(const SampleColumns& states,
                            const SampleColumns& actions,
                            std::span<const double> coefficients,
                            std::span<double> log_probs,
                            std::span<double> grad) const override;
  std::unique_ptr<Policy> Clone() const override;

 private:
  explicit GaussianPolicy(Mlp mean);

  std::span<const double> log_std() const {
    return std::span<const double>(theta_).subspan(mean_.num_params());
  }

  mutable Mlp mean_;
  std::vector<double> theta_;
  mutable std::vector<double> mean_out_;
  mutable std::vector<double> d_mean_;
  // Block scratch: inputs and outputs with a column per sample.
  mutable MlpBatchWorkspace block_ws_;
  mutable Eigen::MatrixXd block_x_, block_mean_, block_d_mean_;
};

}  // namespace remps

#endif  // REMPS_COMMON_POLICY_GAUSSIAN_POLICY_H_
