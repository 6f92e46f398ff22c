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
#include "learner/remps/batched_terms.h"
#include "learner/remps/identifiability.h"

namespace remps {
namespace {

// Bounded parameters are kept this fraction of their range inside the box,
// where log-likelihoods of probabilities stay finite (ω = 0 makes a slip
// impossible).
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
    return (part != Part::kModel ? num_theta : 0) +
           (part != Part::kPolicy ? num_omega : 0);
  }
  int omega_offset() const { return part == Part::kModel ? 0 : num_theta; }
};

// Per-thread state: a policy clone and gradient buffers, so threads share
// nothing mutable. Each thread makes its own (in its own allocation arena), so
// that the per-sample writes of two threads never share a cache line.
struct Workspace {
  std::unique_ptr<Policy> policy;
  std::vector<double> action;
  std::vector<double> all_log_probs;  // log π(a|s) for every action
  std::vector<std::vector<double>>
      grad_omega;  // ∇ω log P(s'|s,a), one per action
  std::vector<double> log_terms;
  std::vector<double> responsibilities;
  std::vector<double> sample_grad;
  std::vector<double> score;  // ∇θ log π(a|s) of one action
};

Workspace MakeWorkspace(const ProjectionInput& input, int num_actions,
                        const Layout& layout) {
  Workspace w;
  w.policy = input.policy->Clone();
  w.action.resize(input.policy->action_dim());
  w.all_log_probs.resize(num_actions);
  w.responsibilities.resize(num_actions);
  w.grad_omega.assign(num_actions, std::vector<double>(layout.num_omega));
  w.log_terms.resize(num_actions);
  w.sample_grad.resize(layout.size());
  w.score.resize(layout.num_theta);
  return w;
}

// The policy-only projection needs no model (REPS on an environment without
// one); every other projection does.
Status ValidateInput(const ProjectionInput& in, bool needs_model = true) {
  if (!in.samples || !in.policy || !in.spec || (needs_model && !in.model)) {
    return InvalidArgumentError(
        "projection: samples, policy, model and spec are required");
  }
  if (in.samples->size() == 0)
    return InvalidArgumentError("projection: no samples");
  const int sd = in.samples->state_dim(), ad = in.samples->action_dim();
  if (in.policy->state_dim() != sd || in.policy->action_dim() != ad ||
      (in.model &&
       (in.model->state_dim() != sd || in.model->action_dim() != ad))) {
    return InvalidArgumentError(
        "projection: samples, policy and model disagree on state or action "
        "dimension");
  }
  if (in.model &&
      in.model->configuration_dim() != in.spec->configuration_space.dim()) {
    return InvalidArgumentError(
        "projection: the model's configuration dimension differs "
        "from the environment's");
  }
  REMPS_RETURN_IF_ERROR(in.spec->configuration_space.Validate(in.omega));
  if (in.num_threads < 1 || in.num_threads > 256) {
    return InvalidArgumentError("projection: num_threads must be in [1, 256]");
  }
  if (!(std::isfinite(in.policy_l2) && in.policy_l2 >= 0)) {
    return InvalidArgumentError(
        "projection: policy_l2 must be finite and >= 0");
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

// The θ and ω that z stands for: the coordinates a projection does not optimise
// keep their current values.
std::span<const double> ThetaPart(const Layout& layout,
                                  std::span<const double> z) {
  return layout.part != Part::kModel ? z.first(layout.num_theta)
                                     : std::span<const double>();
}

std::vector<double> OmegaPart(const ProjectionInput& in, const Layout& layout,
                              std::span<const double> z) {
  if (layout.part == Part::kPolicy) return in.omega;
  const auto part = z.subspan(layout.omega_offset(), layout.num_omega);
  return {part.begin(), part.end()};
}

// ℓ_i and its gradient for one sample; writes into w.loss_grad-sized `grad`.
// Returns ℓ_i and adds scale · ∇ℓ_i into `accumulator` (adding in place saves a
// per-sample clear and copy on the hot path).
using SampleTerm =
    std::function<double(Workspace& w, size_t i, std::span<const double> omega,
                         double scale, std::span<double> accumulator)>;

// ℓ_j of one block into `values`, Σ_j coefficients[j] ∇ℓ_j into `accumulator`
// (batched_terms.h).
using BlockTerm = std::function<void(
    const Policy& policy, BlockWorkspace& w, BlockRange block,
    std::span<const double> omega, std::span<const double> coefficients,
    std::span<double> values, std::span<double> accumulator)>;

// A projection's term in both forms: the batched one evaluates the objective,
// the per-sample one is its reference and gives the per-sample gradients that
// the Fisher scale squares.
struct Terms {
  SampleTerm per_sample;
  BlockTerm block;
};

// One thread's share of the loss and its gradient. The gradient is aligned
// storage: the policies and models add matrix reductions into it, and Eigen
// splits those between vector and scalar code by the destination's
// alignment, so a heap-dependent alignment would change the sums' rounding
// from one run to the next.
struct Partial {
  double loss = 0;
  AlignedVector grad;
};

Partial PerSampleLoss(const ProjectionInput& in, const Layout& layout,
                      int num_actions, const SampleTerm& term,
                      std::span<const double> theta,
                      std::span<const double> omega, size_t begin, size_t end) {
  Workspace w = MakeWorkspace(in, num_actions, layout);
  if (!theta.empty()) REMPS_CHECK(w.policy->SetParams(theta).has_value());
  Partial partial{0, AlignedVector(layout.size(), 0.0)};
  for (size_t i = begin; i < end; ++i) {
    const double weight = in.samples->weight(i);
    if (weight == 0) continue;
    partial.loss -= weight * term(w, i, omega, -weight, partial.grad);
  }
  return partial;
}

Partial BlockedLoss(const ProjectionInput& in, const Layout& layout,
                    int num_actions, const BlockTerm& term,
                    std::span<const double> theta,
                    std::span<const double> omega, size_t begin, size_t end) {
  std::unique_ptr<Policy> policy = in.policy->Clone();
  if (!theta.empty()) REMPS_CHECK(policy->SetParams(theta).has_value());
  BlockWorkspace w = MakeBlockWorkspace(num_actions, layout.num_omega);
  AlignedVector coefficients(kProjectionBlockSize),
      values(kProjectionBlockSize);
  Partial partial{0, AlignedVector(layout.size(), 0.0)};
  for (size_t first = begin; first < end; first += kProjectionBlockSize) {
    const size_t n = std::min(kProjectionBlockSize, end - first);
    for (size_t j = 0; j < n; ++j)
      coefficients[j] = -in.samples->weight(first + j);
    term(*policy, w, {first, n}, omega, {coefficients.data(), n},
         {values.data(), n}, partial.grad);
    // In a local, not partial.loss, which the compiler would keep in memory
    // (a store and a load per sample).
    double loss = partial.loss;
    for (size_t j = 0; j < n; ++j) {
      if (coefficients[j] != 0) loss += coefficients[j] * values[j];
    }
    partial.loss = loss;
  }
  return partial;
}

// The loss −Σ w_i ℓ_i + l2 |θ|² and its gradient, over all threads.
double EvaluateLoss(const ProjectionInput& in, const Layout& layout,
                    int num_actions, const Terms& terms,
                    std::span<const double> z, std::span<double> grad) {
  const std::span<const double> theta = ThetaPart(layout, z);
  const std::vector<double> omega = OmegaPart(in, layout, z);
  std::vector<Partial> partials(std::max(1, in.num_threads));
  ParallelFor(static_cast<int>(partials.size()), in.samples->size(),
              [&](size_t chunk, size_t begin, size_t end) {
                partials[chunk] =
                    in.evaluation == Evaluation::kPerSample
                        ? PerSampleLoss(in, layout, num_actions,
                                        terms.per_sample, theta, omega, begin,
                                        end)
                        : BlockedLoss(in, layout, num_actions, terms.block,
                                      theta, omega, begin, end);
              });
  double loss = 0;
  if (!grad.empty()) std::fill(grad.begin(), grad.end(), 0.0);
  for (const Partial& partial : partials) {  // chunk order: deterministic
    loss += partial.loss;
    for (size_t k = 0; k < grad.size() && k < partial.grad.size(); ++k) {
      grad[k] += partial.grad[k];
    }
  }
  for (size_t k = 0; k < theta.size(); ++k) {
    loss += in.policy_l2 * theta[k] * theta[k];
    if (!grad.empty()) grad[k] += 2 * in.policy_l2 * theta[k];
  }
  return loss;
}

double L2Term(const ProjectionInput& in, const Layout& layout,
              std::span<const double> z) {
  if (layout.part == Part::kModel) return 0;
  double sum = 0;
  for (int k = 0; k < layout.num_theta; ++k) sum += z[k] * z[k];
  return in.policy_l2 * sum;
}

// √ of the diagonal of the weighted Fisher information Σ w_i (∇ℓ_i)² at z: the
// curvature scale of the log-likelihood, used to precondition the search.
std::vector<double> FisherScale(const ProjectionInput& in, const Layout& layout,
                                int num_actions, const Terms& terms,
                                std::span<const double> z) {
  const SampleTerm& term = terms.per_sample;
  const std::span<const double> theta = ThetaPart(layout, z);
  const std::vector<double> omega = OmegaPart(in, layout, z);
  std::vector<std::vector<double>> partials(std::max(1, in.num_threads));
  ParallelFor(static_cast<int>(partials.size()), in.samples->size(),
              [&](size_t chunk, size_t begin, size_t end) {
                Workspace w = MakeWorkspace(in, num_actions, layout);
                if (!theta.empty())
                  REMPS_CHECK(w.policy->SetParams(theta).has_value());
                std::vector<double> sum(layout.size(), 0.0);
                for (size_t i = begin; i < end; ++i) {
                  const double weight = in.samples->weight(i);
                  if (weight == 0) continue;
                  std::fill(w.sample_grad.begin(), w.sample_grad.end(), 0.0);
                  if (!std::isfinite(term(w, i, omega, 1.0, w.sample_grad)))
                    continue;
                  for (size_t k = 0; k < sum.size(); ++k) {
                    sum[k] += weight * w.sample_grad[k] * w.sample_grad[k];
                  }
                }
                partials[chunk] = std::move(sum);
              });
  std::vector<double> scale(layout.size(), 0.0);
  for (const auto& partial : partials) {
    for (size_t k = 0; k < partial.size(); ++k) scale[k] += partial[k];
  }
  for (double& c : scale) c = std::sqrt(c);
  return scale;
}

// Minimises the loss of `terms` over the coordinates of `layout`, with
// `scale` (FisherScale() at the start) computed here unless given.
Result<ProjectionResult> Solve(const ProjectionInput& in, const Layout& layout,
                               int num_actions, const Terms& terms,
                               std::vector<double> scale = {}) {
  StartPoint start = MakeStart(in, layout);
  const Objective objective = [&](std::span<const double> z,
                                  std::span<double> grad) {
    return EvaluateLoss(in, layout, num_actions, terms, z, grad);
  };
  if (scale.empty())
    scale = FisherScale(in, layout, num_actions, terms, start.z);
  ProjectionResult result;
  result.initial_objective =
      -(objective(start.z, {}) - L2Term(in, layout, start.z));
  REMPS_ASSIGN_OR_RETURN(
      const MinimizerResult minimum,
      MinimizeBounded(objective, start.z, start.low, start.high,
                      {.relative_x_tolerance = 1e-8,
                       .relative_f_tolerance = 1e-12,
                       .max_evaluations = in.max_evaluations,
                       .sigmoid_for_finite_bounds = true,
                       .scale = std::move(scale)}));
  result.final_objective = -(minimum.value - L2Term(in, layout, minimum.x));
  result.evaluations = minimum.evaluations;
  result.description = minimum.description;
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
                  double scale, std::span<double> accumulator) {
  const double l = w.policy->LogProbGradient(s.state(i), s.action(i), w.score);
  for (size_t k = 0; k < w.score.size(); ++k)
    accumulator[k] += scale * w.score[k];
  return l;
}

// ℓ = log P_ω(s'_i|s_i,a_i).
double ModelTerm(const WeightedSamples& s, const PreparedTransitions& model,
                 size_t i, std::span<const double> omega, double scale,
                 std::span<double> accumulator, Workspace& w) {
  const double l =
      model.LogDensityGradient(i, s.action(i), omega, w.grad_omega[0]);
  for (size_t k = 0; k < w.grad_omega[0].size(); ++k) {
    accumulator[k] += scale * w.grad_omega[0][k];
  }
  return l;
}

// ℓ = log Σ_a' π_θ(a'|s_i) P_ω(s'_i|s_i,a'), gradient in (θ, ω): with
// responsibilities ρ_a' ∝ π P, ∇ℓ = Σ_a' ρ_a' (∇θ log π(a'|s), ∇ω log
// P(s'|s,a')).
double KernelTerm(const WeightedSamples& s, const PreparedTransitions& model,
                  int num_actions, Workspace& w, size_t i,
                  std::span<const double> omega, double scale,
                  std::span<double> accumulator) {
  w.policy->AllActionLogProbs(s.state(i), w.all_log_probs);
  for (int a = 0; a < num_actions; ++a) {
    w.action[0] = a;
    w.log_terms[a] =
        w.all_log_probs[a] +
        model.LogDensityGradient(i, w.action, omega, w.grad_omega[a]);
  }
  const double lse = Softmax(w.log_terms, w.responsibilities);
  if (!std::isfinite(lse)) return lse;
  const size_t nt = accumulator.size() - w.grad_omega[0].size();
  for (int a = 0; a < num_actions; ++a) {
    const double coefficient = scale * w.responsibilities[a];
    w.responsibilities[a] = coefficient;
    if (coefficient == 0) continue;
    for (size_t k = 0; k < w.grad_omega[a].size(); ++k) {
      accumulator[nt + k] += coefficient * w.grad_omega[a][k];
    }
  }
  w.policy->AccumulateScore(s.state(i), w.all_log_probs, w.responsibilities,
                            accumulator.first(nt));
  return lse;
}

std::unexpected<Error> NotIdentifiable(int kernel_rank, int joint_rank) {
  return MakeError(ErrorCode::kNotIdentifiable,
                   "the state-kernel projection cannot identify (theta, "
                   "omega): the kernel determines " +
                       std::to_string(kernel_rank) +
                       " directions of the parameters where policy and "
                       "model determine " +
                       std::to_string(joint_rank) +
                       " (on the chain P^pi(s1|s) depends on theta and omega "
                       "only through one number); "
                       "use the stationary or the disjoint projection");
}

int NumericalRank(const Eigen::MatrixXd& fisher) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(fisher);
  const Eigen::VectorXd values = eigen.eigenvalues().cwiseAbs();
  const double largest = values.maxCoeff();
  if (!(largest > 0)) return 0;
  return static_cast<int>((values.array() > 1e-9 * largest).count());
}

// Rank of the weighted Fisher information of the kernel likelihood against that
// of the joint policy × model likelihood at (θ, ω): a lower kernel rank means
// the state kernel loses directions of (θ, ω) that the samples do determine.
// For continuous states, where the structural test of identifiability.h does
// not apply. Returns the √ of the kernel information's diagonal, which is
// FisherScale() at that point (so the projection need not compute it again),
// or nothing where there are too many parameters for the test.
Result<std::vector<double>> CheckKernelIdentifiable(
    const ProjectionInput& in, const PreparedTransitions& model,
    int num_actions, std::span<const double> theta,
    std::span<const double> omega_at) {
  const Layout layout{in.policy->num_params(), in.model->configuration_dim(),
                      Part::kBoth};
  const int p = layout.size();
  if (p > kMaxParamsForIdentifiabilityCheck) return std::vector<double>();
  REMPS_RETURN_IF_ERROR(ValidateParams(theta, in.policy->bounds()));
  const std::vector<double> omega(omega_at.begin(), omega_at.end());
  const WeightedSamples& s = *in.samples;
  struct Partial {
    Eigen::MatrixXd kernel, joint;
  };
  std::vector<Partial> partials(std::max(1, in.num_threads));
  // Batched: the information is Gᵀ W G over blocks of per-sample gradient
  // rows G, a symmetric rank-n update.
  const auto blocked = [&](size_t chunk, size_t begin, size_t end) {
    std::unique_ptr<Policy> policy = in.policy->Clone();
    REMPS_CHECK(policy->SetParams(theta).has_value());
    BlockWorkspace w = MakeBlockWorkspace(num_actions, layout.num_omega);
    Eigen::MatrixXd kernel = Eigen::MatrixXd::Zero(p, p), joint = kernel;
    Eigen::MatrixXd g_kernel, g_joint;
    for (size_t first = begin; first < end; first += kProjectionBlockSize) {
      const size_t n = std::min(kProjectionBlockSize, end - first);
      KernelGradientRows(s, model, *policy, num_actions, {first, n}, omega, w,
                         g_kernel, g_joint);
      // As the per-sample test: samples of weight 0 or with a non-finite
      // gradient count for nothing. A row with an inf or a NaN has a
      // non-finite sum.
      const Eigen::ArrayXd row_sums =
          g_kernel.rowwise().sum().array() + g_joint.rowwise().sum().array();
      Eigen::ArrayXd root(static_cast<Eigen::Index>(n));
      bool all_counted = true;
      for (size_t j = 0; j < n; ++j) {
        const double weight = s.weight(first + j);
        const bool counted = weight > 0 && std::isfinite(row_sums[j]);
        root[j] = counted ? std::sqrt(weight) : 0.0;
        all_counted = all_counted && std::isfinite(row_sums[j]);
      }
      if (!all_counted) {  // 0 · inf would still be NaN
        for (size_t j = 0; j < n; ++j) {
          if (root[j] != 0) continue;
          g_kernel.row(static_cast<Eigen::Index>(j)).setZero();
          g_joint.row(static_cast<Eigen::Index>(j)).setZero();
        }
      }
      g_kernel.array().colwise() *= root;
      g_joint.array().colwise() *= root;
      kernel.selfadjointView<Eigen::Lower>().rankUpdate(g_kernel.transpose());
      joint.selfadjointView<Eigen::Lower>().rankUpdate(g_joint.transpose());
    }
    partials[chunk] = {std::move(kernel), std::move(joint)};
  };
  if (in.evaluation == Evaluation::kBatched) {
    ParallelFor(static_cast<int>(partials.size()), s.size(), blocked);
  } else {
    ParallelFor(
        static_cast<int>(partials.size()), s.size(),
        [&](size_t chunk, size_t begin, size_t end) {
          Workspace w = MakeWorkspace(in, num_actions, layout);
          REMPS_CHECK(w.policy->SetParams(theta).has_value());
          Eigen::MatrixXd kernel = Eigen::MatrixXd::Zero(p, p), joint = kernel;
          Eigen::VectorXd g_kernel(p), g_joint(p);
          for (size_t i = begin; i < end; ++i) {
            if (s.weight(i) == 0) continue;
            g_kernel.setZero();
            g_joint.setZero();
            KernelTerm(s, model, num_actions, w, i, omega, 1.0,
                       std::span<double>(g_kernel.data(), p));
            PolicyTerm(s, w, i, 1.0,
                       std::span<double>(g_joint.data(), layout.num_theta));
            ModelTerm(s, model, i, omega, 1.0,
                      std::span<double>(g_joint.data() + layout.num_theta,
                                        layout.num_omega),
                      w);
            if (!g_kernel.allFinite() || !g_joint.allFinite()) continue;
            kernel.selfadjointView<Eigen::Lower>().rankUpdate(g_kernel,
                                                              s.weight(i));
            joint.selfadjointView<Eigen::Lower>().rankUpdate(g_joint,
                                                             s.weight(i));
          }
          partials[chunk] = {std::move(kernel), std::move(joint)};
        });
  }
  Eigen::MatrixXd kernel = Eigen::MatrixXd::Zero(p, p), joint = kernel;
  for (const Partial& partial : partials) {
    kernel += partial.kernel;
    joint += partial.joint;
  }
  kernel = kernel.selfadjointView<Eigen::Lower>();
  joint = joint.selfadjointView<Eigen::Lower>();
  const int kernel_rank = NumericalRank(kernel),
            joint_rank = NumericalRank(joint);
  if (kernel_rank < joint_rank) return NotIdentifiable(kernel_rank, joint_rank);
  std::vector<double> scale(p);
  for (int k = 0; k < p; ++k) scale[k] = std::sqrt(kernel(k, k));
  return scale;
}

Result<int> FiniteActionCount(const EnvSpec& spec, const char* projection) {
  if (spec.action_space.kind() != Space::Kind::kDiscrete) {
    return InvalidArgumentError(
        std::string(projection) + " projection needs a finite action space; " +
        spec.name + " has " + spec.action_space.DebugString());
  }
  return spec.action_space.num_values();
}

// The terms of each projection, bound to their sample set and (for terms with
// a model) the prepared model.
Terms PolicyTerms(const WeightedSamples& s) {
  return {[&s](Workspace& w, size_t i, std::span<const double>, double scale,
               std::span<double> g) { return PolicyTerm(s, w, i, scale, g); },
          [&s](const Policy& policy, BlockWorkspace&, BlockRange block,
               std::span<const double>, std::span<const double> coefficients,
               std::span<double> values, std::span<double> g) {
            PolicyBlock(s, policy, block, coefficients, values, g);
          }};
}

Terms ModelTerms(const WeightedSamples& s, const PreparedTransitions& model) {
  return {[&s, &model](Workspace& w, size_t i, std::span<const double> omega,
                       double scale, std::span<double> g) {
            return ModelTerm(s, model, i, omega, scale, g, w);
          },
          [&s, &model](const Policy&, BlockWorkspace& w, BlockRange block,
                       std::span<const double> omega,
                       std::span<const double> coefficients,
                       std::span<double> values, std::span<double> g) {
            ModelBlock(s, model, block, omega, coefficients, w, values, g);
          }};
}

Terms KernelTerms(const WeightedSamples& s, const PreparedTransitions& model,
                  int num_actions) {
  return {
      [&s, &model, num_actions](Workspace& w, size_t i,
                                std::span<const double> omega, double scale,
                                std::span<double> g) {
        return KernelTerm(s, model, num_actions, w, i, omega, scale, g);
      },
      [&s, &model, num_actions](const Policy& policy, BlockWorkspace& w,
                                BlockRange block, std::span<const double> omega,
                                std::span<const double> coefficients,
                                std::span<double> values, std::span<double> g) {
        KernelBlock(s, model, policy, num_actions, block, omega, coefficients,
                    w, values, g);
      }};
}

}  // namespace

Result<ProjectionResult> ProjectPolicyOnly(const ProjectionInput& in) {
  REMPS_RETURN_IF_ERROR(ValidateInput(in, /*needs_model=*/false));
  const Layout layout{in.policy->num_params(),
                      in.spec->configuration_space.dim(), Part::kPolicy};
  return Solve(in, layout, 1, PolicyTerms(*in.samples));
}

Result<ProjectionResult> ProjectDisjoint(const ProjectionInput& in) {
  REMPS_RETURN_IF_ERROR(ValidateInput(in));
  REMPS_ASSIGN_OR_RETURN(ProjectionResult policy, ProjectPolicyOnly(in));
  const Layout layout{in.policy->num_params(), in.model->configuration_dim(),
                      Part::kModel};
  const WeightedSamples& s = *in.samples;
  const std::unique_ptr<PreparedTransitions> prepared =
      in.model->Prepare(s.states(), s.next_states(), s.size());
  REMPS_ASSIGN_OR_RETURN(ProjectionResult configuration,
                         Solve(in, layout, 1, ModelTerms(s, *prepared)));
  if (in.configuration_bias_correction) {
    const WeightedSamples uniform = s.WithUniformWeights();
    ProjectionInput unweighted = in;
    unweighted.samples = &uniform;
    REMPS_ASSIGN_OR_RETURN(
        const ProjectionResult reference,
        Solve(unweighted, layout, 1, ModelTerms(uniform, *prepared)));
    const ConfigurationSpace& space = in.spec->configuration_space;
    for (size_t k = 0; k < configuration.omega.size(); ++k) {
      configuration.omega[k] =
          std::clamp(in.omega[k] + configuration.omega[k] - reference.omega[k],
                     space.low[k], space.high[k]);
    }
    configuration.evaluations += reference.evaluations;
    configuration.description += " (bias-corrected)";
  }
  policy.omega = configuration.omega;
  policy.initial_objective += configuration.initial_objective;
  policy.final_objective += configuration.final_objective;
  policy.evaluations += configuration.evaluations;
  policy.description =
      "policy: " + policy.description + "; model: " + configuration.description;
  return policy;
}

Result<ProjectionResult> ProjectStateKernel(const ProjectionInput& in) {
  REMPS_RETURN_IF_ERROR(ValidateInput(in));
  REMPS_ASSIGN_OR_RETURN(const int num_actions,
                         FiniteActionCount(*in.spec, "state-kernel"));
  if (in.spec->observation_space.is_finite()) {
    REMPS_ASSIGN_OR_RETURN(
        const KernelRanks ranks,
        FiniteKernelRanks(*in.spec, *in.policy, *in.model, in.omega));
    if (ranks.kernel < ranks.joint)
      return NotIdentifiable(ranks.kernel, ranks.joint);
  }
  const Layout layout{in.policy->num_params(), in.model->configuration_dim(),
                      Part::kBoth};
  const WeightedSamples& s = *in.samples;
  const std::unique_ptr<PreparedTransitions> prepared =
      in.model->Prepare(s.states(), s.next_states(), s.size());
  std::vector<double> scale;
  if (!in.spec->observation_space.is_finite()) {
    // At the start point the projection will use, so that the information's
    // diagonal is its Fisher scale.
    const StartPoint start = MakeStart(in, layout);
    REMPS_ASSIGN_OR_RETURN(
        scale, CheckKernelIdentifiable(in, *prepared, num_actions,
                                       ThetaPart(layout, start.z),
                                       OmegaPart(in, layout, start.z)));
  }
  return Solve(in, layout, num_actions, KernelTerms(s, *prepared, num_actions),
               std::move(scale));
}

Result<double> ProjectionLoss(const ProjectionInput& in, ProjectionTerm term,
                              std::span<const double> z,
                              std::span<double> grad) {
  REMPS_RETURN_IF_ERROR(ValidateInput(in, term != ProjectionTerm::kPolicy));
  const WeightedSamples& s = *in.samples;
  const int num_omega = in.spec->configuration_space.dim();
  const Part part = term == ProjectionTerm::kPolicy  ? Part::kPolicy
                    : term == ProjectionTerm::kModel ? Part::kModel
                                                     : Part::kBoth;
  const Layout layout{in.policy->num_params(), num_omega, part};
  if (static_cast<int>(z.size()) != layout.size() ||
      (!grad.empty() && grad.size() != z.size())) {
    return InvalidArgumentError("projection loss: z has " +
                                std::to_string(z.size()) + " values, not " +
                                std::to_string(layout.size()));
  }
  if (term == ProjectionTerm::kPolicy)
    return EvaluateLoss(in, layout, 1, PolicyTerms(s), z, grad);
  const std::unique_ptr<PreparedTransitions> prepared =
      in.model->Prepare(s.states(), s.next_states(), s.size());
  if (term == ProjectionTerm::kModel)
    return EvaluateLoss(in, layout, 1, ModelTerms(s, *prepared), z, grad);
  REMPS_ASSIGN_OR_RETURN(const int num_actions,
                         FiniteActionCount(*in.spec, "state-kernel"));
  return EvaluateLoss(in, layout, num_actions,
                      KernelTerms(s, *prepared, num_actions), z, grad);
}

}  // namespace remps
