#include "learner/remps/identifiability.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "common/base/random.h"

namespace remps {
namespace {

constexpr int kProbePoints = 3;
constexpr uint64_t kProbeSeed = 0x1de17ULL;

int Rank(const Eigen::MatrixXd& jacobian) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian);
  const Eigen::VectorXd values = svd.singularValues();
  if (values.size() == 0 || !(values(0) > 0)) return 0;
  return static_cast<int>((values.array() > 1e-9 * values(0)).count());
}

// A point near z: bounded coordinates uniform in the middle 80% of their range,
// unbounded ones z_j + N(0, 1).
std::vector<double> Probe(std::span<const double> z,
                          const std::vector<double>& low,
                          const std::vector<double>& high, Rng& rng) {
  std::vector<double> point(z.begin(), z.end());
  for (size_t j = 0; j < point.size(); ++j) {
    if (std::isfinite(low[j]) && std::isfinite(high[j])) {
      point[j] = low[j] + (0.1 + 0.8 * rng.Uniform()) * (high[j] - low[j]);
    } else {
      point[j] += rng.Normal();
    }
  }
  return point;
}

}  // namespace

Result<KernelRanks> FiniteKernelRanks(const EnvSpec& spec, const Policy& policy,
                                      const TransitionModel& model,
                                      std::span<const double> omega) {
  if (!spec.observation_space.is_finite() ||
      spec.action_space.kind() != Space::Kind::kDiscrete) {
    return InvalidArgumentError("kernel ranks need finite states and actions");
  }
  const int S = spec.observation_space.num_values(),
            A = spec.action_space.num_values();
  const int p = policy.num_params(), k = model.configuration_dim(), n = p + k;
  const ParameterBounds bounds = policy.bounds();
  std::vector<double> low = bounds.low, high = bounds.high,
                      z(policy.params().begin(), policy.params().end());
  const ConfigurationSpace& c = spec.configuration_space;
  low.insert(low.end(), c.low.begin(), c.low.end());
  high.insert(high.end(), c.high.begin(), c.high.end());
  z.insert(z.end(), omega.begin(), omega.end());

  auto probe_policy = policy.Clone();
  std::vector<double> state(spec.observation_space.dim()), next(state.size()),
      action(1);
  std::vector<double> g_theta(p), g_omega(k);
  Rng rng(kProbeSeed);
  KernelRanks ranks;
  for (int probe = 0; probe < kProbePoints; ++probe) {
    const std::vector<double> point = Probe(z, low, high, rng);
    const std::span<const double> theta(point.data(), p),
        w(point.data() + p, k);
    REMPS_RETURN_IF_ERROR(probe_policy->SetParams(theta));
    Eigen::MatrixXd kernel = Eigen::MatrixXd::Zero(S * S, n);
    Eigen::MatrixXd joint = Eigen::MatrixXd::Zero(S * A + S * A * S, n);
    for (int s = 0; s < S; ++s) {
      spec.observation_space.ElementAt(s, state);
      for (int a = 0; a < A; ++a) {
        action[0] = a;
        const double pi =
            std::exp(probe_policy->LogProbGradient(state, action, g_theta));
        for (int j = 0; j < p; ++j) joint(s * A + a, j) = pi * g_theta[j];
        for (int s2 = 0; s2 < S; ++s2) {
          spec.observation_space.ElementAt(s2, next);
          const double prob = std::exp(
              model.LogDensityGradient(state, action, next, w, g_omega));
          const int row = S * A + (s * A + a) * S + s2;
          for (int j = 0; j < k; ++j) joint(row, p + j) = prob * g_omega[j];
          for (int j = 0; j < p; ++j)
            kernel(s * S + s2, j) += pi * g_theta[j] * prob;
          for (int j = 0; j < k; ++j)
            kernel(s * S + s2, p + j) += pi * prob * g_omega[j];
        }
      }
    }
    ranks.kernel = std::max(ranks.kernel, Rank(kernel));
    ranks.joint = std::max(ranks.joint, Rank(joint));
  }
  return ranks;
}

}  // namespace remps
