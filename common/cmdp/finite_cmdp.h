// Exact tools for finite Conf-MDPs with a known model: the ground truth that
// tests and the model-based algorithms (exact REMPS, SPMI) rely on.
//
// A FiniteCmdp is a table: P(s'|s,a) and R(s,a,s') for one fixed ω (build one
// per ω), and the initial-state distribution. A tabular policy is a
// row-stochastic S × A matrix. Tables are dense Eigen matrices; these tools are
// meant for small S (tens to hundreds).

#ifndef REMPS_COMMON_CMDP_FINITE_CMDP_H_
#define REMPS_COMMON_CMDP_FINITE_CMDP_H_

#include <Eigen/Core>
#include <functional>
#include <span>
#include <vector>

#include "common/base/status.h"

namespace remps {

struct FiniteCmdp {
  int num_states = 0;
  int num_actions = 0;
  // transition[a] is S × S with rows s and columns s': P(s'|s, a).
  std::vector<Eigen::MatrixXd> transition;
  // reward[a] is S × S: R(s, a, s').
  std::vector<Eigen::MatrixXd> reward;
  Eigen::VectorXd initial;  // μ₀(s)

  // Checks shapes, that rows and μ₀ are probability vectors, and finiteness.
  Status Validate() const;
};

// A parametric family of finite CMDPs: the table for each ω (the chain's
// ChainFiniteCmdp).
using FiniteCmdpFamily =
    std::function<FiniteCmdp(std::span<const double> omega)>;

// π(a|s) as an S × A row-stochastic matrix.
using TabularPolicy = Eigen::MatrixXd;

// Checks that `policy` is S × A, finite and row-stochastic.
Status ValidatePolicy(const FiniteCmdp& cmdp, const TabularPolicy& policy);

// P^π(s'|s) = Σ_a π(a|s) P(s'|s,a).
Eigen::MatrixXd StateKernel(const FiniteCmdp& cmdp,
                            const TabularPolicy& policy);

// r^π(s) = Σ_a π(a|s) Σ_s' P(s'|s,a) R(s,a,s').
Eigen::VectorXd ExpectedReward(const FiniteCmdp& cmdp,
                               const TabularPolicy& policy);

// The stationary distribution μ of a state kernel: μᵀ K = μᵀ, Σ μ = 1. Fails
// with kNotIdentifiable when K has more than one recurrent class (μ is not
// unique).
Result<Eigen::VectorXd> StationaryDistribution(const Eigen::MatrixXd& kernel);

// Average reward J = Σ_s μ(s) r^π(s) under the stationary distribution.
Result<double> AverageReward(const FiniteCmdp& cmdp,
                             const TabularPolicy& policy);

// Discounted values for γ ∈ [0, 1): v = (I − γP^π)⁻¹ r^π; q(s,a); u(s,a,s')
// (thesis eq. 3.6: u = R(s,a,s') + γ v(s')).
struct DiscountedValues {
  Eigen::VectorXd v;               // S
  Eigen::MatrixXd q;               // S × A
  std::vector<Eigen::MatrixXd> u;  // u[a] is S × S'
};
Result<DiscountedValues> EvaluatePolicy(const FiniteCmdp& cmdp,
                                        const TabularPolicy& policy,
                                        double gamma);

// The γ-discounted state distribution d(s) = (1−γ) μ₀ᵀ (I − γP^π)⁻¹ (sums to
// one).
Result<Eigen::VectorXd> DiscountedStateDistribution(const FiniteCmdp& cmdp,
                                                    const TabularPolicy& policy,
                                                    double gamma);

// Value iteration: the optimal v*, q* and a greedy deterministic policy,
// stopping when the sup-norm change falls below `tolerance` (or after
// max_iterations: then it fails).
struct ValueIterationResult {
  Eigen::VectorXd v;
  Eigen::MatrixXd q;
  TabularPolicy greedy_policy;
  int iterations = 0;
};
Result<ValueIterationResult> ValueIteration(const FiniteCmdp& cmdp,
                                            double gamma, double tolerance,
                                            int max_iterations);

}  // namespace remps

#endif  // REMPS_COMMON_CMDP_FINITE_CMDP_H_
