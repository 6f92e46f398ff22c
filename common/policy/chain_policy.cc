#include "common/policy/chain_policy.h"

#include <cmath>

namespace remps {

Result<std::unique_ptr<ChainPolicy>> ChainPolicy::Create(int state_dim,
                                                         double theta) {
  if (state_dim <= 0)
    return InvalidArgumentError("chain policy needs state_dim > 0");
  auto policy = std::unique_ptr<ChainPolicy>(new ChainPolicy(state_dim, 0.5));
  REMPS_RETURN_IF_ERROR(policy->SetParams({&theta, 1}));
  return policy;
}

Status ChainPolicy::SetParams(std::span<const double> theta) {
  REMPS_RETURN_IF_ERROR(ValidateParams(theta, bounds()));
  theta_ = theta[0];
  return OkStatus();
}

double ChainPolicy::Sample(std::span<const double> /*state*/, Rng& rng,
                           std::span<double> action) const {
  const bool forward = rng.Uniform() < theta_;
  action[0] = forward ? 0.0 : 1.0;
  return std::log(forward ? theta_ : 1.0 - theta_);
}

double ChainPolicy::LogProb(std::span<const double> /*state*/,
                            std::span<const double> action) const {
  return std::log(action[0] == 0.0 ? theta_ : 1.0 - theta_);
}

double ChainPolicy::LogProbGradient(std::span<const double> state,
                                    std::span<const double> action,
                                    std::span<double> grad) const {
  const bool forward = action[0] == 0.0;
  const double p = forward ? theta_ : 1.0 - theta_;
  grad[0] = p > 0 ? (forward ? 1.0 : -1.0) / p : 0.0;
  return LogProb(state, action);
}

std::unique_ptr<Policy> ChainPolicy::Clone() const {
  return std::unique_ptr<Policy>(new ChainPolicy(*this));
}

}  // namespace remps
