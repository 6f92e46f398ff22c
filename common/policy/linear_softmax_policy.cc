#include "common/policy/linear_softmax_policy.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/base/check.h"
#include "common/math/log_sum_exp.h"

namespace remps {

Result<std::unique_ptr<LinearSoftmaxPolicy>> LinearSoftmaxPolicy::Create(
    int state_dim, int num_actions) {
  if (state_dim <= 0 || num_actions < 2) {
    return InvalidArgumentError(
        "linear softmax policy needs state_dim > 0 and at least 2 actions, "
        "got " +
        std::to_string(state_dim) + " and " + std::to_string(num_actions));
  }
  return std::unique_ptr<LinearSoftmaxPolicy>(
      new LinearSoftmaxPolicy(state_dim, num_actions));
}

LinearSoftmaxPolicy::LinearSoftmaxPolicy(int state_dim, int num_actions)
    : state_dim_(state_dim),
      num_actions_(num_actions),
      theta_(num_actions * (state_dim + 1), 0.0),
      logits_(num_actions),
      probabilities_(num_actions) {}

ParameterBounds LinearSoftmaxPolicy::bounds() const {
  const double inf = std::numeric_limits<double>::infinity();
  return {std::vector<double>(theta_.size(), -inf),
          std::vector<double>(theta_.size(), inf)};
}

Status LinearSoftmaxPolicy::SetParams(std::span<const double> theta) {
  REMPS_RETURN_IF_ERROR(ValidateParams(theta, bounds()));
  probabilities_of_ = nullptr;
  std::copy(theta.begin(), theta.end(), theta_.begin());
  return OkStatus();
}

double LinearSoftmaxPolicy::Probabilities(
    std::span<const double> state, std::span<double> probabilities) const {
  const int stride = state_dim_ + 1;
  for (int a = 0; a < num_actions_; ++a) {
    const double* w = theta_.data() + a * stride;
    double logit = w[state_dim_];
    for (int i = 0; i < state_dim_; ++i) logit += w[i] * state[i];
    logits_[a] = logit;
  }
  return Softmax(logits_, probabilities);
}

double LinearSoftmaxPolicy::Sample(std::span<const double> state, Rng& rng,
                                   std::span<double> action) const {
  // The hot path of every discrete-action rollout: one exp per non-maximal
  // action and one log, by sampling from the unnormalised weights exp(logit −
  // max).
  const int stride = state_dim_ + 1;
  double max_logit = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < num_actions_; ++a) {
    const double* w = theta_.data() + a * stride;
    double logit = w[state_dim_];
    for (int i = 0; i < state_dim_; ++i) logit += w[i] * state[i];
    logits_[a] = logit;
    max_logit = std::max(max_logit, logit);
  }
  double total = 0;
  for (int a = 0; a < num_actions_; ++a) {
    const double weight =
        logits_[a] == max_logit ? 1.0 : std::exp(logits_[a] - max_logit);
    probabilities_[a] = weight;
    total += weight;
  }
  const double threshold = rng.Uniform() * total;
  double cumulative = 0;
  int chosen = num_actions_ - 1;
  for (int a = 0; a + 1 < num_actions_; ++a) {
    cumulative += probabilities_[a];
    if (threshold < cumulative) {
      chosen = a;
      break;
    }
  }
  action[0] = chosen;
  return logits_[chosen] - max_logit - std::log(total);
}

double LinearSoftmaxPolicy::LogProb(std::span<const double> state,
                                    std::span<const double> action) const {
  const double lse = Probabilities(state, probabilities_);
  return logits_[static_cast<int>(action[0])] - lse;
}

double LinearSoftmaxPolicy::LogProbGradient(std::span<const double> state,
                                            std::span<const double> action,
                                            std::span<double> grad) const {
  const double lse = Probabilities(state, probabilities_);
  const int chosen = static_cast<int>(action[0]);
  const int stride = state_dim_ + 1;
  // ∂ log π(a|s)/∂(w_b, b_b) = (1[a = b] − π(b|s)) · (s, 1).
  for (int b = 0; b < num_actions_; ++b) {
    const double coefficient = (b == chosen ? 1.0 : 0.0) - probabilities_[b];
    double* g = grad.data() + b * stride;
    for (int i = 0; i < state_dim_; ++i) g[i] = coefficient * state[i];
    g[state_dim_] = coefficient;
  }
  return logits_[chosen] - lse;
}

void LinearSoftmaxPolicy::AllActionLogProbs(std::span<const double> state,
                                            std::span<double> log_probs) const {
  REMPS_DCHECK(static_cast<int>(log_probs.size()) == num_actions_);
  const double lse = Probabilities(state, probabilities_);
  for (int a = 0; a < num_actions_; ++a) log_probs[a] = logits_[a] - lse;
}

void LinearSoftmaxPolicy::AccumulateScore(std::span<const double> state,
                                          std::span<const double> log_probs,
                                          std::span<const double> coefficients,
                                          std::span<double> grad) const {
  double total = 0;
  for (int a = 0; a < num_actions_; ++a) total += coefficients[a];
  const int stride = state_dim_ + 1;
  for (int b = 0; b < num_actions_; ++b) {
    const double c = coefficients[b] - total * std::exp(log_probs[b]);
    if (c == 0) continue;
    double* block = grad.data() + b * stride;
    for (int i = 0; i < state_dim_; ++i) block[i] += c * state[i];
    block[state_dim_] += c;
  }
}

namespace {

// n × actions, column a holding action a's values (the action-major layout).
using ColumnsMap = Eigen::Map<Eigen::ArrayXXd>;
using ConstColumnsMap = Eigen::Map<const Eigen::ArrayXXd>;

}  // namespace

void LinearSoftmaxPolicy::AllActionLogProbsBlock(
    const SampleColumns& states, std::span<double> log_probs) const {
  const Eigen::Index n = static_cast<Eigen::Index>(states.n);
  if (n == 0) return;
  const auto s = states.matrix();
  ColumnsMap logits(log_probs.data(), n, num_actions_);
  const int stride = state_dim_ + 1;
  for (int a = 0; a < num_actions_; ++a) {
    const Eigen::Map<const Eigen::VectorXd> w(theta_.data() + a * stride,
                                              state_dim_);
    logits.col(a).matrix().noalias() = s * w;
    logits.col(a) += theta_[a * stride + state_dim_];
  }
  block_probabilities_.resize(static_cast<size_t>(n * num_actions_));
  probabilities_of_ = states.data;
  probabilities_n_ = states.n;
  ColumnsMap p(block_probabilities_.data(), n, num_actions_);
  if (num_actions_ == 2) {
    // One exp and one log per sample.
    Eigen::ArrayXd lse(n);
    const size_t size = states.n;
    PairSoftmax({logits.col(0).data(), size}, {logits.col(1).data(), size},
                {lse.data(), size}, {p.col(0).data(), size},
                {p.col(1).data(), size});
    logits.colwise() -= lse;
    return;
  }
  // log π = logit − (max + log Σ_a e^{logit − max}).
  Eigen::ArrayXd max = logits.col(0);
  for (int a = 1; a < num_actions_; ++a) max = max.max(logits.col(a));
  for (int a = 0; a < num_actions_; ++a) p.col(a) = (logits.col(a) - max).exp();
  const Eigen::ArrayXd sum = p.rowwise().sum();
  p.colwise() /= sum;
  logits.colwise() -= max + sum.log();
}

// d = c − (Σ_a c_a) π, n × actions: the mixture score's coefficient on each
// action's logit (π kept from AllActionLogProbsBlock() on these states, or
// else e^{log π}).
void LinearSoftmaxPolicy::LogitCoefficients(
    const SampleColumns& states, std::span<const double> log_probs,
    std::span<const double> coefficients) const {
  const Eigen::Index n = static_cast<Eigen::Index>(states.n);
  const ConstColumnsMap logp(log_probs.data(), n, num_actions_);
  const ConstColumnsMap c(coefficients.data(), n, num_actions_);
  const Eigen::ArrayXd total = c.rowwise().sum();
  block_scores_.resize(static_cast<size_t>(n * num_actions_));
  ColumnsMap d(block_scores_.data(), n, num_actions_);
  if (probabilities_of_ == states.data && probabilities_n_ == states.n) {
    d = c - ConstColumnsMap(block_probabilities_.data(), n, num_actions_)
                    .colwise() *
                total;
  } else {
    d = c - logp.exp().colwise() * total;
  }
}

void LinearSoftmaxPolicy::AccumulateScoreBlock(
    const SampleColumns& states, std::span<const double> log_probs,
    std::span<const double> coefficients, std::span<double> grad) const {
  const Eigen::Index n = static_cast<Eigen::Index>(states.n);
  if (n == 0) return;
  // Σ_a c_a ∇ log π(a|s) = (c − (Σ_a c_a) π) ⊗ (s, 1).
  LogitCoefficients(states, log_probs, coefficients);
  const ConstColumnsMap d(block_scores_.data(), n, num_actions_);
  const auto s = states.matrix();
  const int stride = state_dim_ + 1;
  for (int b = 0; b < num_actions_; ++b) {
    Eigen::Map<Eigen::VectorXd> g(grad.data() + b * stride, state_dim_);
    g.noalias() += s.transpose() * d.col(b).matrix();
    const double bias = d.col(b).sum();
    grad[b * stride + state_dim_] += bias;
  }
}

void LinearSoftmaxPolicy::ScoreRowsBlock(const SampleColumns& states,
                                         std::span<const double> log_probs,
                                         std::span<const double> coefficients,
                                         std::span<double> scores) const {
  const Eigen::Index n = static_cast<Eigen::Index>(states.n);
  if (n == 0) return;
  LogitCoefficients(states, log_probs, coefficients);
  const ConstColumnsMap d(block_scores_.data(), n, num_actions_);
  ColumnsMap out(scores.data(), n, num_params());
  const int stride = state_dim_ + 1;
  for (int b = 0; b < num_actions_; ++b) {
    for (int i = 0; i < state_dim_; ++i) {
      out.col(b * stride + i) =
          d.col(b) * Eigen::Map<const Eigen::ArrayXd>(states.column(i), n);
    }
    out.col(b * stride + state_dim_) = d.col(b);
  }
}

void LinearSoftmaxPolicy::LogProbGradientBlock(
    const SampleColumns& states, const SampleColumns& actions,
    std::span<const double> coefficients, std::span<double> log_probs,
    std::span<double> grad) const {
  const size_t n = states.n;
  if (n == 0) return;
  block_log_probs_.resize(n * num_actions_);
  AllActionLogProbsBlock(states, block_log_probs_);
  // ∇ log π(a_j|s_j) is the mixture score with coefficient c_j on the chosen
  // action only.
  block_coefficients_.assign(n * num_actions_, 0.0);
  for (size_t j = 0; j < n; ++j) {
    const size_t a = static_cast<size_t>(actions(j, 0));
    log_probs[j] = block_log_probs_[a * n + j];
    block_coefficients_[a * n + j] = coefficients[j];
  }
  AccumulateScoreBlock(states, block_log_probs_, block_coefficients_, grad);
}

std::unique_ptr<Policy> LinearSoftmaxPolicy::Clone() const {
  return std::unique_ptr<Policy>(new LinearSoftmaxPolicy(*this));
}

}  // namespace remps
