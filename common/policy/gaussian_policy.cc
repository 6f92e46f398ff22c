#include "common/policy/gaussian_policy.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace remps {
namespace {

// log σ is kept in a range where σ and 1/σ² are finite and meaningful.
constexpr double kMinLogStd = -20.0;
constexpr double kMaxLogStd = 5.0;

}  // namespace

Result<std::unique_ptr<GaussianPolicy>> GaussianPolicy::Create(
    int state_dim, int action_dim, const GaussianPolicyOptions& options) {
  REMPS_ASSIGN_OR_RETURN(
      Mlp mean, Mlp::Create(state_dim, options.hidden_widths, action_dim));
  if (!(options.initial_log_std >= kMinLogStd &&
        options.initial_log_std <= kMaxLogStd)) {
    return OutOfRangeError(
        "gaussian policy initial_log_std must be in [-20, 5]");
  }
  Rng rng(options.init_seed);
  mean.InitRandom(rng, options.initial_weight_scale);
  auto policy =
      std::unique_ptr<GaussianPolicy>(new GaussianPolicy(std::move(mean)));
  for (int j = 0; j < action_dim; ++j) {
    policy->theta_[policy->mean_.num_params() + j] = options.initial_log_std;
  }
  return policy;
}

GaussianPolicy::GaussianPolicy(Mlp mean)
    : mean_(std::move(mean)),
      theta_(mean_.num_params() + mean_.output_dim(), 0.0),
      mean_out_(mean_.output_dim()),
      d_mean_(mean_.output_dim()) {
  std::copy(mean_.params().begin(), mean_.params().end(), theta_.begin());
}

ParameterBounds GaussianPolicy::bounds() const {
  const double inf = std::numeric_limits<double>::infinity();
  ParameterBounds b{std::vector<double>(theta_.size(), -inf),
                    std::vector<double>(theta_.size(), inf)};
  for (int j = 0; j < action_dim(); ++j) {
    b.low[mean_.num_params() + j] = kMinLogStd;
    b.high[mean_.num_params() + j] = kMaxLogStd;
  }
  return b;
}

Status GaussianPolicy::SetParams(std::span<const double> theta) {
  REMPS_RETURN_IF_ERROR(ValidateParams(theta, bounds()));
  std::copy(theta.begin(), theta.end(), theta_.begin());
  mean_.SetParams(std::span<const double>(theta_).first(mean_.num_params()));
  return OkStatus();
}

double GaussianPolicy::Sample(std::span<const double> state, Rng& rng,
                              std::span<double> action) const {
  mean_.Forward(state, mean_out_);
  const auto ls = log_std();
  double log_prob = 0;
  for (int j = 0; j < action_dim(); ++j) {
    const double z = rng.Normal();
    action[j] = mean_out_[j] + std::exp(ls[j]) * z;
    log_prob += -0.5 * z * z - ls[j];
  }
  return log_prob - 0.5 * action_dim() * std::log(2 * std::numbers::pi);
}

double GaussianPolicy::LogProb(std::span<const double> state,
                               std::span<const double> action) const {
  mean_.Forward(state, mean_out_);
  const auto ls = log_std();
  double log_prob = 0;
  for (int j = 0; j < action_dim(); ++j) {
    const double z = (action[j] - mean_out_[j]) * std::exp(-ls[j]);
    log_prob += -0.5 * z * z - ls[j];
  }
  return log_prob - 0.5 * action_dim() * std::log(2 * std::numbers::pi);
}

double GaussianPolicy::LogProbGradient(std::span<const double> state,
                                       std::span<const double> action,
                                       std::span<double> grad) const {
  const double log_prob = LogProb(state, action);  // runs Forward for Backward
  const auto ls = log_std();
  const int mean_params = mean_.num_params();
  for (int j = 0; j < action_dim(); ++j) {
    const double inv_var = std::exp(-2 * ls[j]);
    const double diff = action[j] - mean_out_[j];
    d_mean_[j] = diff * inv_var;                        // ∂/∂m_j
    grad[mean_params + j] = diff * diff * inv_var - 1;  // ∂/∂ log σ_j
  }
  std::fill(grad.begin(), grad.begin() + mean_params, 0.0);
  mean_.Backward(d_mean_, grad.first(mean_params));
  return log_prob;
}

void GaussianPolicy::LogProbGradientBlock(const SampleColumns& states,
                                          const SampleColumns& actions,
                                          std::span<const double> coefficients,
                                          std::span<double> log_probs,
                                          std::span<double> grad) const {
  const Eigen::Index n = static_cast<Eigen::Index>(states.n);
  if (n == 0) return;
  const int ad = action_dim(), mean_params = mean_.num_params();
  block_x_ = states.matrix().transpose();
  mean_.ForwardBatch(block_x_, block_mean_, block_ws_);
  const auto ls = log_std();
  const Eigen::Map<const Eigen::ArrayXd> c(coefficients.data(), n);
  Eigen::Map<Eigen::ArrayXd> log_prob(log_probs.data(), n);
  log_prob.setConstant(-0.5 * ad * std::log(2 * std::numbers::pi));
  block_d_mean_.resize(ad, n);
  for (int k = 0; k < ad; ++k) {
    const Eigen::ArrayXd diff =
        Eigen::Map<const Eigen::ArrayXd>(actions.column(k), n) -
        block_mean_.row(k).transpose().array();
    const Eigen::ArrayXd z = diff * std::exp(-ls[k]);
    log_prob += -0.5 * z * z - ls[k];
    // ∂/∂m_k = diff/σ², ∂/∂log σ_k = z² − 1, each weighted by c_j.
    block_d_mean_.row(k) =
        (c * diff * std::exp(-2 * ls[k])).matrix().transpose();
    grad[mean_params + k] += (c * (z * z - 1)).sum();
  }
  mean_.BackwardBatch(block_d_mean_, block_ws_, grad.first(mean_params));
}

std::unique_ptr<Policy> GaussianPolicy::Clone() const {
  return std::unique_ptr<Policy>(new GaussianPolicy(*this));
}

}  // namespace remps
