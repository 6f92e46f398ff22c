#include "common/cmdp/finite_cmdp.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

namespace remps {
namespace {

constexpr double kProbabilityTolerance = 1e-9;

Status ValidateGamma(double gamma) {
  if (!(gamma >= 0.0 && gamma < 1.0)) {
    return InvalidArgumentError("discount gamma must be in [0, 1), got " +
                                std::to_string(gamma));
  }
  return OkStatus();
}

bool IsProbabilityVector(const Eigen::VectorXd& p) {
  return p.allFinite() && (p.array() >= -kProbabilityTolerance).all() &&
         std::abs(p.sum() - 1.0) < 1e-6;
}

}  // namespace

Status FiniteCmdp::Validate() const {
  if (num_states <= 0 || num_actions <= 0) {
    return InvalidArgumentError(
        "finite cmdp needs at least one state and action");
  }
  if (static_cast<int>(transition.size()) != num_actions ||
      static_cast<int>(reward.size()) != num_actions) {
    return InvalidArgumentError(
        "finite cmdp needs one transition and reward table "
        "per action");
  }
  for (int a = 0; a < num_actions; ++a) {
    const std::string which = "action " + std::to_string(a);
    if (transition[a].rows() != num_states ||
        transition[a].cols() != num_states || reward[a].rows() != num_states ||
        reward[a].cols() != num_states) {
      return InvalidArgumentError(which + ": tables must be S × S");
    }
    if (!reward[a].allFinite()) {
      return InvalidArgumentError(which + ": reward table is not finite");
    }
    for (int s = 0; s < num_states; ++s) {
      if (!IsProbabilityVector(transition[a].row(s).transpose())) {
        return InvalidArgumentError(which + ", state " + std::to_string(s) +
                                    ": P(.|s,a) is not a probability vector");
      }
    }
  }
  if (initial.size() != num_states || !IsProbabilityVector(initial)) {
    return InvalidArgumentError(
        "initial distribution is not a probability vector "
        "over the states");
  }
  return OkStatus();
}

Status ValidatePolicy(const FiniteCmdp& cmdp, const TabularPolicy& policy) {
  if (policy.rows() != cmdp.num_states || policy.cols() != cmdp.num_actions) {
    return InvalidArgumentError("tabular policy must be " +
                                std::to_string(cmdp.num_states) + " × " +
                                std::to_string(cmdp.num_actions));
  }
  for (int s = 0; s < cmdp.num_states; ++s) {
    if (!IsProbabilityVector(policy.row(s).transpose())) {
      return InvalidArgumentError("policy row " + std::to_string(s) +
                                  " is not a probability vector");
    }
  }
  return OkStatus();
}

Eigen::MatrixXd StateKernel(const FiniteCmdp& cmdp,
                            const TabularPolicy& policy) {
  Eigen::MatrixXd kernel =
      Eigen::MatrixXd::Zero(cmdp.num_states, cmdp.num_states);
  for (int a = 0; a < cmdp.num_actions; ++a) {
    kernel += policy.col(a).asDiagonal() * cmdp.transition[a];
  }
  return kernel;
}

Eigen::VectorXd ExpectedReward(const FiniteCmdp& cmdp,
                               const TabularPolicy& policy) {
  Eigen::VectorXd r = Eigen::VectorXd::Zero(cmdp.num_states);
  for (int a = 0; a < cmdp.num_actions; ++a) {
    const Eigen::VectorXd r_a =
        cmdp.transition[a].cwiseProduct(cmdp.reward[a]).rowwise().sum();
    r += policy.col(a).cwiseProduct(r_a);
  }
  return r;
}

Result<Eigen::VectorXd> StationaryDistribution(const Eigen::MatrixXd& kernel) {
  const int n = static_cast<int>(kernel.rows());
  if (n == 0 || kernel.cols() != n || !kernel.allFinite()) {
    return InvalidArgumentError(
        "state kernel must be a finite non-empty square matrix");
  }
  // Solve (Kᵀ − I) μ = 0 together with 1ᵀμ = 1, as a least-squares system. A
  // unique stationary distribution exists iff Kᵀ − I has rank n − 1.
  Eigen::MatrixXd system(n + 1, n);
  system.topRows(n) = kernel.transpose() - Eigen::MatrixXd::Identity(n, n);
  system.row(n).setOnes();
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 1);
  rhs(n) = 1.0;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(system);
  qr.setThreshold(1e-10);
  if (qr.rank() < n) {
    return MakeError(
        ErrorCode::kNotIdentifiable,
        "the state kernel has several recurrent classes; its stationary "
        "distribution is not unique");
  }
  Eigen::VectorXd mu = qr.solve(rhs);
  mu = mu.cwiseMax(0.0);
  mu /= mu.sum();
  return mu;
}

Result<double> AverageReward(const FiniteCmdp& cmdp,
                             const TabularPolicy& policy) {
  REMPS_RETURN_IF_ERROR(cmdp.Validate());
  REMPS_RETURN_IF_ERROR(ValidatePolicy(cmdp, policy));
  REMPS_ASSIGN_OR_RETURN(const Eigen::VectorXd mu,
                         StationaryDistribution(StateKernel(cmdp, policy)));
  return mu.dot(ExpectedReward(cmdp, policy));
}

Result<DiscountedValues> EvaluatePolicy(const FiniteCmdp& cmdp,
                                        const TabularPolicy& policy,
                                        double gamma) {
  REMPS_RETURN_IF_ERROR(ValidateGamma(gamma));
  REMPS_RETURN_IF_ERROR(cmdp.Validate());
  REMPS_RETURN_IF_ERROR(ValidatePolicy(cmdp, policy));
  const int n = cmdp.num_states;
  const Eigen::MatrixXd system =
      Eigen::MatrixXd::Identity(n, n) - gamma * StateKernel(cmdp, policy);
  DiscountedValues values;
  values.v = system.partialPivLu().solve(ExpectedReward(cmdp, policy));
  values.q.resize(n, cmdp.num_actions);
  values.u.resize(cmdp.num_actions);
  for (int a = 0; a < cmdp.num_actions; ++a) {
    values.u[a] = cmdp.reward[a].rowwise() + gamma * values.v.transpose();
    values.q.col(a) =
        cmdp.transition[a].cwiseProduct(values.u[a]).rowwise().sum();
  }
  return values;
}

Result<Eigen::VectorXd> DiscountedStateDistribution(const FiniteCmdp& cmdp,
                                                    const TabularPolicy& policy,
                                                    double gamma) {
  REMPS_RETURN_IF_ERROR(ValidateGamma(gamma));
  REMPS_RETURN_IF_ERROR(cmdp.Validate());
  REMPS_RETURN_IF_ERROR(ValidatePolicy(cmdp, policy));
  const int n = cmdp.num_states;
  const Eigen::MatrixXd system = Eigen::MatrixXd::Identity(n, n) -
                                 gamma * StateKernel(cmdp, policy).transpose();
  return Eigen::VectorXd((1.0 - gamma) *
                         system.partialPivLu().solve(cmdp.initial));
}

Result<ValueIterationResult> ValueIteration(const FiniteCmdp& cmdp,
                                            double gamma, double tolerance,
                                            int max_iterations) {
  REMPS_RETURN_IF_ERROR(ValidateGamma(gamma));
  REMPS_RETURN_IF_ERROR(cmdp.Validate());
  if (!(tolerance > 0) || max_iterations <= 0) {
    return InvalidArgumentError(
        "value iteration needs tolerance > 0 and "
        "max_iterations > 0");
  }
  const int n = cmdp.num_states;
  ValueIterationResult result;
  result.v = Eigen::VectorXd::Zero(n);
  result.q = Eigen::MatrixXd::Zero(n, cmdp.num_actions);
  for (int it = 1; it <= max_iterations; ++it) {
    for (int a = 0; a < cmdp.num_actions; ++a) {
      const Eigen::MatrixXd u =
          cmdp.reward[a].rowwise() + gamma * result.v.transpose();
      result.q.col(a) = cmdp.transition[a].cwiseProduct(u).rowwise().sum();
    }
    const Eigen::VectorXd next = result.q.rowwise().maxCoeff();
    const double change = (next - result.v).lpNorm<Eigen::Infinity>();
    result.v = next;
    result.iterations = it;
    if (change < tolerance) {
      result.greedy_policy = TabularPolicy::Zero(n, cmdp.num_actions);
      for (int s = 0; s < n; ++s) {
        Eigen::Index best;
        result.q.row(s).maxCoeff(&best);
        result.greedy_policy(s, best) = 1.0;
      }
      return result;
    }
  }
  return MakeError(ErrorCode::kNumerical,
                   "value iteration did not converge in " +
                       std::to_string(max_iterations) + " iterations");
}

}  // namespace remps
