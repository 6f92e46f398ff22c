#include "learner/remps/projection.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>

#include "common/base/check.h"
#include "common/base/parallel.h"
#include "common/cmdp/finite_cmdp.h"
#include "common/math/bounded_minimizer.h"
#include "common/math/log_sum_exp.h"
#include "learner/remps/identifiability.h"

namespace remps {
namespace {

// Bounded parameters are kept this fraction of their range inside the box, where
// log-likelihoods of probabilities stay finite (ω = 0 makes a slip impossible).
constexpr double kBoundMargin = 1e-9;
// The Fisher-rank identifiability test runs for at most this many parameters.
constexpr int kMaxParamsForIdentifiabilityCheck = 64;

enum class Part { kPolicy, kModel, kBoth };

// Which coordinates of z a projection optimises: θ (policy), ω (model) or both.
struct Layout {
  int num_theta = 0;
  int num_omega = 0;
  Part part = Part::kBoth;
  int size() const {
    return (part != Part::kModel ? num_theta : 0) + (part != Part::kPolicy ? num_omega : 0);
  }
  int omega_offset() const { return part == Part::kModel ? 0 : num_theta; }
};

// Per-thread state: a policy clone and gradient buffers, so threads share nothing
// mutable.
struct Workspace {
  std::unique_ptr<Policy> policy;
  std::vector<double> action;
  std::vector<std::vector<double>> grad_theta;  // one per action (kernel mixture)
  std::vector<std::vector<double>> grad_omega;
  std::vector<double> log_terms;
  std::vector<double> loss_grad;
  double loss = 0;
};

std::vector<Workspace> MakeWorkspaces(const ProjectionInput& input, int num_actions,
                                      const Layout& layout) {
  std::vector<Workspace> workspaces(std::max(1, input.num_threads));
  for (Workspace& w : workspaces) {
    w.policy = input.policy->Clone();
    w.action.resize(input.policy->action_dim());
    w.grad_theta.assign(num_actions, std::vector<double>(layout.num_theta));
    w.grad_omega.assign(num_actions, std::vector<double>(layout.num_omega));
    w.log_terms.resize(num_actions);
    w.loss_grad.resize(layout.size());
  }
  return workspaces;
}

Status ValidateInput(const ProjectionInput& in) {
  if (!in.samples || !in.policy || !in.model || !in.spec) {
    return InvalidArgumentError("projection: samples, policy, model and spec are required");
  }
  if (in.samples->size() == 0) return InvalidArgumentError("projection: no samples");
  const int sd = in.samples->state_dim(), ad = in.samples->action_dim();
  if (in.policy->state_dim() != sd || in.model->state_dim() != sd ||
      in.policy->action_dim() != ad || in.model->action_dim() != ad) {
    return InvalidArgumentError(
        "projection: samples, policy and model disagree on state or action dimension");
  }
  if (in.model->configuration_dim() != in.spec->configuration_space.dim()) {
    return InvalidArgumentError("projection: the model's configuration dimension differs "
                                "from the environment's");
  }
  REMPS_RETURN_IF_ERROR(in.spec->configuration_space.Validate(in.omega));
  if (in.num_threads < 1 || in.num_threads > 256) {
    return InvalidArgumentError("projection: num_threads must be in [1, 256]");
  }
  if (!(std::isfinite(in.policy_l2) && in.policy_l2 >= 0)) {
    return InvalidArgumentError("projection: policy_l2 must be finite and >= 0");
  }
  return OkStatus();
}

void AppendBounds(std::span<const double> low, std::span<const double> high,
                  std::vector<double>& out_low, std::vector<double>& out_high) {
  for (size_t i = 0; i < low.size(); ++i) {
    const double range = high[i] - low[i];
    const double margin = std::isfinite(range) ? kBoundMargin * range : 0.0;
    out_low.push_back(low[i] + margin);
    out_high.push_back(high[i] - margin);
  }
}

struct StartPoint {
  std::vector<double> z, low, high;
};

StartPoint MakeStart(const ProjectionInput& in, const Layout& layout) {
  StartPoint start;
  if (layout.part != Part::kModel) {
    const ParameterBounds b = in.policy->bounds();
    AppendBounds(b.low, b.high, start.low, start.high);
    const auto theta = in.policy->params();
    start.z.insert(start.z.end(), theta.begin(), theta.end());
  }
  if (layout.part != Part::kPolicy) {
    const ConfigurationSpace& c = in.spec->configuration_space;
    AppendBounds(c.low, c.high, start.low, start.high);
    start.z.insert(start.z.end(), in.omega.begin(), in.omega.end());
  }
  for (size_t i = 0; i < start.z.size(); ++i) {
    start.z[i] = std::clamp(start.z[i], start.low[i], start.high[i]);
  }
  return start;
}

// ℓ_i and its gradient for one sample; writes into w.loss_grad-sized `grad`.
using SampleTerm = std::function<double(Workspace& w, size_t i, std::span<const double> omega,
                                        std::span<double> grad)>;

// The loss −Σ w_i ℓ_i + l2 |θ|² and its gradient, over all threads.
double EvaluateLoss(const ProjectionInput& in, const Layout& layout,
                    std::vector<Workspace>& workspaces, const SampleTerm& term,
                    std::span<const double> z, std::span<double> grad) {
  const std::span<const double> theta =
      layout.part != Part::kModel ? z.first(layout.num_theta) : std::span<const double>();
  std::vector<double> omega = in.omega;
  if (layout.part != Part::kPolicy) {
    const auto part = z.subspan(layout.omega_offset(), layout.num_omega);
    omega.assign(part.begin(), part.end());
  }
  ParallelFor(static_cast<int>(workspaces.size()), in.samples->size(),
              [&](size_t chunk, size_t begin, size_t end) {
                Workspace& w = workspaces[chunk];
                if (!theta.empty()) REMPS_CHECK(w.policy->SetParams(theta).has_value());
                std::fill(w.loss_grad.begin(), w.loss_grad.end(), 0.0);
                std::vector<double> sample_grad(w.loss_grad.size());
                w.loss = 0;
                for (size_t i = begin; i < end; ++i) {
                  const double weight = in.samples->weight(i);
                  if (weight == 0) continue;
                  const double l = term(w, i, omega, sample_grad);
                  w.loss -= weight * l;
                  for (size_t k = 0; k < sample_grad.size(); ++k) {
                    w.loss_grad[k] -= weight * sample_grad[k];
                  }
                }
              });
  double loss = 0;
  if (!grad.empty()) std::fill(grad.begin(), grad.end(), 0.0);
  for (const Workspace& w : workspaces) {  // chunk order: deterministic
    loss += w.loss;
    for (size_t k = 0; k < grad.size(); ++k) grad[k] += w.loss_grad[k];
  }
  for (size_t k = 0; k < theta.size(); ++k) {
    loss += in.policy_l2 * theta[k] * theta[k];
    if (!grad.empty()) grad[k] += 2 * in.policy_l2 * theta[k];
  }
  return loss;
}

double L2Term(const ProjectionInput& in, const Layout& layout, std::span<const double> z) {
  if (layout.part == Part::kModel) return 0;
  double sum = 0;
  for (int k = 0; k < layout.num_theta; ++k) sum += z[k] * z[k];
  return in.policy_l2 * sum;
}

// Minimises the loss of `term` over the coordinates of `layout`.
Result<ProjectionResult> Solve(const ProjectionInput& in, const Layout& layout,
                               int num_actions, const SampleTerm& term) {
  std::vector<Workspace> workspaces = MakeWorkspaces(in, num_actions, layout);
  StartPoint start = MakeStart(in, layout);
  const Objective objective = [&](std::span<const double> z, std::span<double> grad) {
    return EvaluateLoss(in, layout, workspaces, term, z, grad);
  };
  ProjectionResult result;
  result.initial_objective = -(objective(start.z, {}) - L2Term(in, layout, start.z));
  REMPS_ASSIGN_OR_RETURN(
      const MinimizerResult minimum,
      MinimizeBounded(objective, start.z, start.low, start.high,
                      {.relative_x_tolerance = 1e-8, .relative_f_tolerance = 1e-12,
                       .max_evaluations = in.max_evaluations,
                       .sigmoid_for_finite_bounds = true}));
  result.final_objective = -(minimum.value - L2Term(in, layout, minimum.x));
  result.evaluations = minimum.evaluations;
  result.status = minimum.status;
  const auto theta = in.policy->params();
  result.theta.assign(theta.begin(), theta.end());
  result.omega = in.omega;
  if (layout.part != Part::kModel) {
    std::copy_n(minimum.x.begin(), layout.num_theta, result.theta.begin());
  }
  if (layout.part != Part::kPolicy) {
    std::copy_n(minimum.x.begin() + layout.omega_offset(), layout.num_omega,
                result.omega.begin());
  }
  return result;
}

// ℓ = log π_θ(a_i|s_i).
double PolicyTerm(const WeightedSamples& s, Workspace& w, size_t i,
                  std::span<double> grad) {
  return w.policy->LogProbGradient(s.state(i), s.action(i), grad);
}

// ℓ = log P_ω(s'_i|s_i,a_i).
double ModelTerm(const WeightedSamples& s, const TransitionModel& model, size_t i,
                 std::span<const double> omega, std::span<double> grad) {
  return model.LogDensityGradient(s.state(i), s.action(i), s.next_state(i), omega, grad);
}

// ℓ = log Σ_a' π_θ(a'|s_i) P_ω(s'_i|s_i,a'), gradient in (θ, ω).
double KernelTerm(const WeightedSamples& s, const TransitionModel& model, int num_actions,
                  Workspace& w, size_t i, std::span<const double> omega,
                  std::span<double> grad) {
  for (int a = 0; a < num_actions; ++a) {
    w.action[0] = a;
    w.log_terms[a] = w.policy->LogProbGradient(s.state(i), w.action, w.grad_theta[a]) +
                     model.LogDensityGradient(s.state(i), w.action, s.next_state(i), omega,
                                              w.grad_omega[a]);
  }
  const double lse = LogSumExp(w.log_terms);
  std::fill(grad.begin(), grad.end(), 0.0);
  if (!std::isfinite(lse)) return lse;
  const size_t nt = w.grad_theta[0].size();
  for (int a = 0; a < num_actions; ++a) {
    const double responsibility = std::exp(w.log_terms[a] - lse);
    if (responsibility == 0) continue;
    for (size_t k = 0; k < nt; ++k) grad[k] += responsibility * w.grad_theta[a][k];
    for (size_t k = 0; k < w.grad_omega[a].size(); ++k) {
      grad[nt + k] += responsibility * w.grad_omega[a][k];
    }
  }
  return lse;
}

std::unexpected<Error> NotIdentifiable(int kernel_rank, int joint_rank) {
  return MakeError(
      ErrorCode::kNotIdentifiable,
      "the state-kernel projection cannot identify (theta, omega): the kernel determines " +
          std::to_string(kernel_rank) + " directions of the parameters where policy and "
          "model determine " + std::to_string(joint_rank) +
          " (on the chain P^pi(s1|s) depends on theta and omega only through one number); "
          "use the stationary or the disjoint projection");
}

int NumericalRank(const Eigen::MatrixXd& fisher) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(fisher);
  const Eigen::VectorXd values = eigen.eigenvalues().cwiseAbs();
  const double largest = values.maxCoeff();
  if (!(largest > 0)) return 0;
  return static_cast<int>((values.array() > 1e-9 * largest).count());
}

// Rank of the weighted Fisher information of the kernel likelihood against that of the
// joint policy × model likelihood at (θ, ω): a lower kernel rank means the state kernel
// loses directions of (θ, ω) that the samples do determine, so its maximiser is not
// locally unique. Checked at the solution: a start point can be degenerate by accident
// (on the chain's line θ + ω = 1 both states' kernels have parallel gradients).
Status CheckKernelIdentifiable(const ProjectionInput& in, int num_actions,
                               std::span<const double> theta,
                               std::span<const double> omega_at) {
  const Layout layout{in.policy->num_params(), in.model->configuration_dim(), Part::kBoth};
  const int p = layout.size();
  if (p > kMaxParamsForIdentifiabilityCheck) return OkStatus();
  std::vector<Workspace> ws = MakeWorkspaces(in, num_actions, layout);
  Workspace& w = ws.front();
  REMPS_RETURN_IF_ERROR(w.policy->SetParams(theta));
  const std::vector<double> omega(omega_at.begin(), omega_at.end());
  Eigen::MatrixXd kernel = Eigen::MatrixXd::Zero(p, p), joint = kernel;
  Eigen::VectorXd g_kernel(p), g_joint(p);
  const WeightedSamples& s = *in.samples;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s.weight(i) == 0) continue;
    KernelTerm(s, *in.model, num_actions, w, i, omega,
               std::span<double>(g_kernel.data(), p));
    PolicyTerm(s, w, i, std::span<double>(g_joint.data(), layout.num_theta));
    ModelTerm(s, *in.model, i, omega,
              std::span<double>(g_joint.data() + layout.num_theta, layout.num_omega));
    if (!g_kernel.allFinite() || !g_joint.allFinite()) continue;
    kernel.noalias() += s.weight(i) * g_kernel * g_kernel.transpose();
    joint.noalias() += s.weight(i) * g_joint * g_joint.transpose();
  }
  const int kernel_rank = NumericalRank(kernel), joint_rank = NumericalRank(joint);
  if (kernel_rank < joint_rank) return NotIdentifiable(kernel_rank, joint_rank);
  return OkStatus();
}

Result<int> FiniteActionCount(const EnvSpec& spec, const char* projection) {
  if (spec.action_space.kind() != Space::Kind::kDiscrete) {
    return InvalidArgumentError(std::string(projection) +
                                " projection needs a finite action space; " + spec.name +
                                " has " + spec.action_space.DebugString());
  }
  return spec.action_space.num_values();
}

}  // namespace

Result<ProjectionResult> ProjectPolicyOnly(const ProjectionInput& in) {
  REMPS_RETURN_IF_ERROR(ValidateInput(in));
  const Layout layout{in.policy->num_params(), in.model->configuration_dim(), Part::kPolicy};
  const WeightedSamples& s = *in.samples;
  return Solve(in, layout, 1,
               [&s](Workspace& w, size_t i, std::span<const double>, std::span<double> g) {
                 return PolicyTerm(s, w, i, g);
               });
}

Result<ProjectionResult> ProjectDisjoint(const ProjectionInput& in) {
  REMPS_ASSIGN_OR_RETURN(ProjectionResult policy, ProjectPolicyOnly(in));
  const Layout layout{in.policy->num_params(), in.model->configuration_dim(), Part::kModel};
  const WeightedSamples& s = *in.samples;
  const TransitionModel& model = *in.model;
  REMPS_ASSIGN_OR_RETURN(
      ProjectionResult configuration,
      Solve(in, layout, 1,
            [&s, &model](Workspace&, size_t i, std::span<const double> omega,
                         std::span<double> g) { return ModelTerm(s, model, i, omega, g); }));
  policy.omega = configuration.omega;
  policy.initial_objective += configuration.initial_objective;
  policy.final_objective += configuration.final_objective;
  policy.evaluations += configuration.evaluations;
  policy.status = "policy: " + policy.status + "; model: " + configuration.status;
  return policy;
}

Result<ProjectionResult> ProjectStateKernel(const ProjectionInput& in) {
  REMPS_RETURN_IF_ERROR(ValidateInput(in));
  REMPS_ASSIGN_OR_RETURN(const int num_actions, FiniteActionCount(*in.spec, "state-kernel"));
  if (in.spec->observation_space.is_finite()) {
    REMPS_ASSIGN_OR_RETURN(const KernelRanks ranks,
                           FiniteKernelRanks(*in.spec, *in.policy, *in.model, in.omega));
    if (ranks.kernel < ranks.joint) return NotIdentifiable(ranks.kernel, ranks.joint);
  }
  const Layout layout{in.policy->num_params(), in.model->configuration_dim(), Part::kBoth};
  const WeightedSamples& s = *in.samples;
  const TransitionModel& model = *in.model;
  REMPS_ASSIGN_OR_RETURN(
      ProjectionResult result,
      Solve(in, layout, num_actions,
            [&s, &model, num_actions](Workspace& w, size_t i, std::span<const double> omega,
                                      std::span<double> g) {
              return KernelTerm(s, model, num_actions, w, i, omega, g);
            }));
  if (!in.spec->observation_space.is_finite()) {
    REMPS_RETURN_IF_ERROR(
        CheckKernelIdentifiable(in, num_actions, result.theta, result.omega));
  }
  return result;
}

}  // namespace remps
