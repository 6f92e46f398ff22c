#include "learner/remps/batched_terms.h"

#include <Eigen/Core>
#include <cmath>

#include "common/math/log_sum_exp.h"

namespace remps {
namespace {

using ArrayMap = Eigen::Map<Eigen::ArrayXd>;
using ConstArrayMap = Eigen::Map<const Eigen::ArrayXd>;
// n × k, column c holding the n values of one action or component.
using ColumnsMap = Eigen::Map<Eigen::ArrayXXd>;

// accumulator[k] += Σ_j c_j g[k·n + j] over the samples with c_j ≠ 0: a zero
// coefficient must not turn an infinite g into NaN. Eigen 3.4 evaluates a
// select() without vector instructions, so it is only the fallback for a
// block whose plain product is not finite.
void AddWeightedGradient(ConstArrayMap coefficients, std::span<const double> g,
                         std::span<double> accumulator) {
  const Eigen::Index n = coefficients.size();
  for (size_t k = 0; k < accumulator.size(); ++k) {
    const ConstArrayMap column(g.data() + k * n, n);
    double sum = (coefficients * column).sum();
    if (!std::isfinite(sum))
      sum = (coefficients != 0).select(coefficients * column, 0.0).sum();
    accumulator[k] += sum;
  }
}

// ℓ_j = log Σ_a e^{t_ja} into values and c_j ρ_ja = c_j e^{t_ja − ℓ_j} into
// rho, for any number of actions. Rows whose terms are all −inf (or one +inf)
// have no finite ℓ: they keep ℓ = max and get no gradient. Eigen 3.4
// evaluates select() without vector instructions, so it runs only where such
// a row exists, and never inside an exp or a log.
void GeneralKernelSoftmax(const ColumnsMap& t, const ConstArrayMap& c,
                          std::span<double> values, ColumnsMap& rho) {
  const Eigen::Index n = t.rows(), na = t.cols();
  Eigen::ArrayXd max = t.col(0);
  for (Eigen::Index a = 1; a < na; ++a) max = max.max(t.col(a));
  const bool all_finite = max.isFinite().all();
  if (!all_finite) max = max.isFinite().select(max, 0.0);
  for (Eigen::Index a = 0; a < na; ++a) rho.col(a) = (t.col(a) - max).exp();
  const Eigen::ArrayXd sum = rho.rowwise().sum();
  ArrayMap value(values.data(), n);
  value = max + sum.log();
  Eigen::ArrayXd scale = c / sum;
  if (!all_finite) {
    for (Eigen::Index j = 0; j < n; ++j) {
      const double row_max = t.row(j).maxCoeff();
      if (std::isfinite(row_max)) continue;
      value[j] = row_max;
      scale[j] = 0;
    }
  }
  rho.colwise() *= scale;
}

}  // namespace

BlockWorkspace MakeBlockWorkspace(int num_actions, int num_omega) {
  const size_t a = static_cast<size_t>(num_actions);
  BlockWorkspace w;
  w.log_pi.resize(a * kProjectionBlockSize);
  w.log_p.resize(a * kProjectionBlockSize);
  w.grad_omega.resize(a * num_omega * kProjectionBlockSize);
  w.responsibility.resize(a * kProjectionBlockSize);
  w.actions.resize(a * kProjectionBlockSize);
  for (size_t k = 0; k < a; ++k) {
    std::fill_n(w.actions.begin() + k * kProjectionBlockSize,
                kProjectionBlockSize, static_cast<double>(k));
  }
  return w;
}

// The kernel term's first half, shared by its value and its gradient rows:
// log π of every action into w.log_pi, log P and ∂ω log P of every action into
// w.log_p and w.grad_omega, ℓ_j = log Σ_a e^{t_ja} with t = log π + log P into
// values, and c_j ρ_ja = c_j e^{t_ja − ℓ_j} into w.responsibility.
void KernelResponsibilities(const WeightedSamples& samples,
                            const PreparedTransitions& model,
                            const Policy& policy, size_t na, BlockRange block,
                            std::span<const double> omega,
                            std::span<const double> coefficients,
                            BlockWorkspace& w, std::span<double> values) {
  const size_t n = block.n, dw = omega.size();
  policy.AllActionLogProbsBlock(samples.StateColumns(block.first, n),
                                {w.log_pi.data(), na * n});
  for (size_t a = 0; a < na; ++a) {
    const SampleColumns action{w.actions.data() + a * kProjectionBlockSize, n,
                               n, 1};
    model.LogDensityGradientBlock(block.first, action, omega,
                                  {w.log_p.data() + a * n, n},
                                  {w.grad_omega.data() + a * dw * n, dw * n});
  }
  ColumnsMap t(w.log_p.data(), n, na);
  t += ColumnsMap(w.log_pi.data(), n, na);
  ColumnsMap rho(w.responsibility.data(), n, na);
  const ConstArrayMap c(coefficients.data(), n);
  if (na == 2) {
    PairSoftmax({w.log_p.data(), n}, {w.log_p.data() + n, n}, values.first(n),
                {w.responsibility.data(), n}, {w.responsibility.data() + n, n});
    rho.colwise() *= c;
  } else {
    GeneralKernelSoftmax(t, c, values.first(n), rho);
  }
}

void KernelBlock(const WeightedSamples& samples,
                 const PreparedTransitions& model, const Policy& policy,
                 int num_actions, BlockRange block,
                 std::span<const double> omega,
                 std::span<const double> coefficients, BlockWorkspace& w,
                 std::span<double> values, std::span<double> accumulator) {
  const size_t n = block.n;
  const size_t dw = omega.size(), na = static_cast<size_t>(num_actions);
  KernelResponsibilities(samples, model, policy, na, block, omega, coefficients,
                         w, values);
  const ColumnsMap rho(w.responsibility.data(), n, na);
  const size_t nt = accumulator.size() - dw;
  for (size_t a = 0; a < na; ++a) {
    AddWeightedGradient(ConstArrayMap(rho.col(a).data(), n),
                        {w.grad_omega.data() + a * dw * n, dw * n},
                        accumulator.subspan(nt));
  }
  policy.AccumulateScoreBlock(
      samples.StateColumns(block.first, n), {w.log_pi.data(), na * n},
      {w.responsibility.data(), na * n}, accumulator.first(nt));
}

void KernelGradientRows(const WeightedSamples& samples,
                        const PreparedTransitions& model, const Policy& policy,
                        int num_actions, BlockRange block,
                        std::span<const double> omega, BlockWorkspace& w,
                        Eigen::MatrixXd& kernel, Eigen::MatrixXd& joint) {
  const size_t n = block.n;
  const size_t dw = omega.size(), na = static_cast<size_t>(num_actions);
  const Eigen::Index rows = static_cast<Eigen::Index>(n);
  const int nt = policy.num_params();
  const SampleColumns states = samples.StateColumns(block.first, n);
  // ℓ and the responsibilities with unit coefficients.
  const AlignedVector ones(n, 1.0);
  AlignedVector values(n);
  KernelResponsibilities(samples, model, policy, na, block, omega, ones, w,
                         values);
  const std::span<const double> log_pi(w.log_pi.data(), na * n);
  const ColumnsMap rho(w.responsibility.data(), rows, na);
  kernel.resize(rows, nt + static_cast<Eigen::Index>(dw));
  joint.resize(rows, nt + static_cast<Eigen::Index>(dw));
  policy.ScoreRowsBlock(states, log_pi, {w.responsibility.data(), na * n},
                        {kernel.data(), n * nt});
  // The taken action's one-hot coefficients, and its model gradient.
  const SampleColumns taken = samples.ActionColumns(block.first, n);
  AlignedVector one_hot(na * n, 0.0);
  for (size_t j = 0; j < n; ++j)
    one_hot[static_cast<size_t>(taken(j, 0)) * n + j] = 1.0;
  policy.ScoreRowsBlock(states, log_pi, one_hot, {joint.data(), n * nt});
  for (size_t j = 0; j < n; ++j) {
    if (!std::isfinite(values[j]))
      kernel.row(static_cast<Eigen::Index>(j)).setZero();
  }
  for (size_t k = 0; k < dw; ++k) {
    auto kernel_column = kernel.col(nt + static_cast<Eigen::Index>(k)).array();
    kernel_column.setZero();
    for (size_t a = 0; a < na; ++a) {
      kernel_column +=
          rho.col(a) *
          ConstArrayMap(w.grad_omega.data() + a * dw * n + k * n, rows);
    }
    for (size_t j = 0; j < n; ++j) {
      const size_t a = static_cast<size_t>(taken(j, 0));
      joint(static_cast<Eigen::Index>(j), nt + static_cast<Eigen::Index>(k)) =
          w.grad_omega[a * dw * n + k * n + j];
    }
  }
}

void PolicyBlock(const WeightedSamples& samples, const Policy& policy,
                 BlockRange block, std::span<const double> coefficients,
                 std::span<double> values, std::span<double> accumulator) {
  policy.LogProbGradientBlock(samples.StateColumns(block.first, block.n),
                              samples.ActionColumns(block.first, block.n),
                              coefficients, values.first(block.n), accumulator);
}

void ModelBlock(const WeightedSamples& samples,
                const PreparedTransitions& model, BlockRange block,
                std::span<const double> omega,
                std::span<const double> coefficients, BlockWorkspace& w,
                std::span<double> values, std::span<double> accumulator) {
  const size_t n = block.n;
  const std::span<double> grad(w.grad_omega.data(), omega.size() * n);
  model.LogDensityGradientBlock(block.first,
                                samples.ActionColumns(block.first, n), omega,
                                values.first(n), grad);
  AddWeightedGradient(ConstArrayMap(coefficients.data(), n), grad, accumulator);
}

}  // namespace remps
