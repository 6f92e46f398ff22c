#include "common/math/mlp.h"

#include <cmath>
#include <string>

#include "common/base/check.h"

namespace remps {
namespace {

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// tanh through Eigen's vectorised exp: tanh z = 1 − 2 / (e^{2z} + 1). Eigen
// has no vectorised tanh for double, and the scalar one dominated the cost of
// evaluating a learned model over a projection's samples. Exact to ~1e-16
// absolute; saturates correctly (e^{2z} = inf gives 1, 0 gives −1).
template <typename Derived>
auto FastTanh(const Eigen::ArrayBase<Derived>& z) {
  return 1.0 - 2.0 / ((2.0 * z).exp() + 1.0);
}

}  // namespace

Result<Mlp> Mlp::Create(int input_dim, const std::vector<int>& hidden_widths,
                        int output_dim) {
  std::vector<int> widths;
  widths.push_back(input_dim);
  widths.insert(widths.end(), hidden_widths.begin(), hidden_widths.end());
  widths.push_back(output_dim);
  for (size_t i = 0; i < widths.size(); ++i) {
    if (widths[i] <= 0) {
      return InvalidArgumentError("mlp layer " + std::to_string(i) +
                                  " has width " + std::to_string(widths[i]) +
                                  "; every width must be positive");
    }
  }
  return Mlp(std::move(widths));
}

Mlp::Mlp(std::vector<int> widths) : widths_(std::move(widths)) {
  int offset = 0;
  for (int l = 0; l + 1 < static_cast<int>(widths_.size()); ++l) {
    offsets_.push_back(offset);
    offset += widths_[l + 1] * (widths_[l] + 1);
  }
  params_.assign(offset, 0.0);
  Reserve(ws_);
}

void Mlp::Reserve(MlpWorkspace& ws) const {
  if (ws.activations.size() == widths_.size() - 1 &&
      ws.activations[0].size() == widths_[0] &&
      ws.deltas.back().size() == widths_.back()) {
    return;
  }
  ws.activations.resize(widths_.size() - 1);
  ws.deltas.resize(widths_.size() - 1);
  for (size_t l = 0; l + 1 < widths_.size(); ++l) {
    ws.activations[l].setZero(widths_[l]);
    ws.deltas[l].setZero(widths_[l + 1]);
  }
}

void Mlp::SetParams(std::span<const double> theta) {
  REMPS_CHECK(theta.size() == params_.size());
  std::copy(theta.begin(), theta.end(), params_.begin());
}

void Mlp::InitRandom(Rng& rng, double scale) {
  std::fill(params_.begin(), params_.end(), 0.0);
  for (int l = 0; l < num_layers(); ++l) {
    const double std = scale / std::sqrt(static_cast<double>(widths_[l]));
    const int count = widths_[l + 1] * widths_[l];
    for (int i = 0; i < count; ++i)
      params_[WeightOffset(l) + i] = std * rng.Normal();
  }
}

void Mlp::Forward(std::span<const double> x, std::span<double> y) const {
  Forward(x, y, ws_);
}

void Mlp::Backward(std::span<const double> dy, std::span<double> grad) const {
  REMPS_DCHECK(static_cast<int>(dy.size()) == output_dim());
  REMPS_DCHECK(grad.size() == params_.size());
  const int last = num_layers() - 1;
  ws_.deltas[last] = Eigen::Map<const Eigen::VectorXd>(dy.data(), dy.size());
  for (int l = last; l >= 0; --l) {
    const int in = widths_[l], out = widths_[l + 1];
    Eigen::Map<RowMajorMatrix> gw(grad.data() + WeightOffset(l), out, in);
    Eigen::Map<Eigen::VectorXd> gb(grad.data() + BiasOffset(l), out);
    gw.noalias() += ws_.deltas[l] * ws_.activations[l].transpose();
    gb += ws_.deltas[l];
    if (l > 0) {
      Eigen::Map<const RowMajorMatrix> w(params_.data() + WeightOffset(l), out,
                                         in);
      ws_.deltas[l - 1].noalias() = w.transpose() * ws_.deltas[l];
      ws_.deltas[l - 1].array() *= 1.0 - ws_.activations[l].array().square();
    }
  }
}

void Mlp::Forward(std::span<const double> x, std::span<double> y,
                  MlpWorkspace& ws) const {
  REMPS_DCHECK(static_cast<int>(x.size()) == input_dim());
  Reserve(ws);
  ws.activations[0] = Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
  ForwardLayers(0, y, ws);
}

void Mlp::ForwardFromFirstPreActivation(std::span<const double> z,
                                        std::span<double> y,
                                        MlpWorkspace& ws) const {
  REMPS_DCHECK(static_cast<int>(z.size()) == first_width());
  REMPS_DCHECK(static_cast<int>(y.size()) == output_dim());
  Reserve(ws);
  Eigen::Map<const Eigen::VectorXd> pre(z.data(), z.size());
  if (num_layers() == 1) {
    Eigen::Map<Eigen::VectorXd>(y.data(), y.size()) = pre;
    return;
  }
  ws.activations[1] = FastTanh(pre.array());
  ForwardLayers(1, y, ws);
}

void Mlp::ForwardLayers(int first, std::span<double> y,
                        MlpWorkspace& ws) const {
  REMPS_DCHECK(static_cast<int>(y.size()) == output_dim());
  for (int l = first; l < num_layers(); ++l) {
    const int in = widths_[l], out = widths_[l + 1];
    Eigen::Map<const RowMajorMatrix> w(params_.data() + WeightOffset(l), out,
                                       in);
    Eigen::Map<const Eigen::VectorXd> b(params_.data() + BiasOffset(l), out);
    if (l + 1 == num_layers()) {
      Eigen::Map<Eigen::VectorXd>(y.data(), out).noalias() =
          w * ws.activations[l] + b;
    } else {
      ws.activations[l + 1].noalias() = w * ws.activations[l] + b;
      ws.activations[l + 1] = FastTanh(ws.activations[l + 1].array());
    }
  }
}

void Mlp::FirstPreActivationGradient(std::span<const double> dy,
                                     MlpWorkspace& ws,
                                     std::span<double> dz) const {
  REMPS_DCHECK(static_cast<int>(dy.size()) == output_dim());
  REMPS_DCHECK(static_cast<int>(dz.size()) == first_width());
  const int last = num_layers() - 1;
  ws.deltas[last] = Eigen::Map<const Eigen::VectorXd>(dy.data(), dy.size());
  for (int l = last; l > 0; --l) {
    const int in = widths_[l], out = widths_[l + 1];
    Eigen::Map<const RowMajorMatrix> w(params_.data() + WeightOffset(l), out,
                                       in);
    ws.deltas[l - 1].noalias() = w.transpose() * ws.deltas[l];
    ws.deltas[l - 1].array() *= 1.0 - ws.activations[l].array().square();
  }
  Eigen::Map<Eigen::VectorXd>(dz.data(), dz.size()) = ws.deltas[0];
}

void Mlp::InputGradient(std::span<const double> dy, MlpWorkspace& ws,
                        std::span<double> dx) const {
  REMPS_DCHECK(static_cast<int>(dx.size()) == input_dim());
  FirstPreActivationGradient(
      dy, ws, {ws.deltas[0].data(), static_cast<size_t>(ws.deltas[0].size())});
  Eigen::Map<const RowMajorMatrix> w(params_.data(), widths_[1], widths_[0]);
  Eigen::Map<Eigen::VectorXd>(dx.data(), dx.size()).noalias() =
      w.transpose() * ws.deltas[0];
}

void Mlp::ForwardBatch(const Eigen::MatrixXd& x, Eigen::MatrixXd& y,
                       MlpBatchWorkspace& ws) const {
  REMPS_DCHECK(x.rows() == input_dim());
  ws.activations.resize(num_layers());
  ws.deltas.resize(num_layers());
  ws.activations[0] = x;
  ForwardBatchLayers(0, y, ws);
}

void Mlp::ForwardBatchFromFirstPreActivation(const Eigen::MatrixXd& z,
                                             Eigen::MatrixXd& y,
                                             MlpBatchWorkspace& ws) const {
  REMPS_DCHECK(z.rows() == first_width());
  ws.activations.resize(num_layers());
  ws.deltas.resize(num_layers());
  if (num_layers() == 1) {
    y = z;
    return;
  }
  ws.activations[1] = FastTanh(z.array());
  ForwardBatchLayers(1, y, ws);
}

void Mlp::ForwardBatchLayers(int first, Eigen::MatrixXd& y,
                             MlpBatchWorkspace& ws) const {
  for (int l = first; l < num_layers(); ++l) {
    const int in = widths_[l], out = widths_[l + 1];
    Eigen::Map<const RowMajorMatrix> w(params_.data() + WeightOffset(l), out,
                                       in);
    Eigen::Map<const Eigen::VectorXd> b(params_.data() + BiasOffset(l), out);
    Eigen::MatrixXd& target = l + 1 == num_layers() ? y : ws.activations[l + 1];
    target.noalias() = w * ws.activations[l];
    target.colwise() += b;
    if (l + 1 < num_layers()) target = FastTanh(target.array());
  }
}

void Mlp::FirstPreActivationGradientBatch(const Eigen::MatrixXd& dy,
                                          MlpBatchWorkspace& ws,
                                          Eigen::MatrixXd& dz) const {
  REMPS_DCHECK(dy.rows() == output_dim());
  const int last = num_layers() - 1;
  if (last == 0) {
    dz = dy;
    return;
  }
  ws.deltas[last] = dy;
  for (int l = last; l > 0; --l) {
    const int in = widths_[l], out = widths_[l + 1];
    Eigen::Map<const RowMajorMatrix> w(params_.data() + WeightOffset(l), out,
                                       in);
    Eigen::MatrixXd& delta = l == 1 ? dz : ws.deltas[l - 1];
    delta.noalias() = w.transpose() * ws.deltas[l];
    delta.array() *= 1.0 - ws.activations[l].array().square();
  }
}

void Mlp::BackwardBatch(const Eigen::MatrixXd& dy, MlpBatchWorkspace& ws,
                        std::span<double> grad) const {
  REMPS_DCHECK(dy.rows() == output_dim());
  REMPS_DCHECK(grad.size() == params_.size());
  const int last = num_layers() - 1;
  ws.deltas[last] = dy;
  for (int l = last; l >= 0; --l) {
    const int in = widths_[l], out = widths_[l + 1];
    Eigen::Map<RowMajorMatrix> gw(grad.data() + WeightOffset(l), out, in);
    Eigen::Map<Eigen::VectorXd> gb(grad.data() + BiasOffset(l), out);
    gw.noalias() += ws.deltas[l] * ws.activations[l].transpose();
    // Summed into an Eigen-owned (aligned) vector first: evaluated straight
    // into `grad`, the sum's split between vector and scalar code, and so
    // its rounding, would follow where the caller's buffer happens to start.
    const Eigen::VectorXd bias_gradient = ws.deltas[l].rowwise().sum();
    gb += bias_gradient;
    if (l > 0) {
      Eigen::Map<const RowMajorMatrix> w(params_.data() + WeightOffset(l), out,
                                         in);
      ws.deltas[l - 1].noalias() = w.transpose() * ws.deltas[l];
      ws.deltas[l - 1].array() *= 1.0 - ws.activations[l].array().square();
    }
  }
}

}  // namespace remps
