#include "common/math/mlp.h"

#include <cmath>
#include <string>

#include "common/base/check.h"

namespace remps {
namespace {

using RowMajorMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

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
  activations_.resize(widths_.size() - 1);
  deltas_.resize(widths_.size() - 1);
  for (size_t l = 0; l + 1 < widths_.size(); ++l) {
    activations_[l].setZero(widths_[l]);
    deltas_[l].setZero(widths_[l + 1]);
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
  REMPS_DCHECK(static_cast<int>(x.size()) == input_dim());
  REMPS_DCHECK(static_cast<int>(y.size()) == output_dim());
  activations_[0] = Eigen::Map<const Eigen::VectorXd>(x.data(), x.size());
  for (int l = 0; l < num_layers(); ++l) {
    const int in = widths_[l], out = widths_[l + 1];
    Eigen::Map<const RowMajorMatrix> w(params_.data() + WeightOffset(l), out,
                                       in);
    Eigen::Map<const Eigen::VectorXd> b(params_.data() + BiasOffset(l), out);
    if (l + 1 == num_layers()) {
      Eigen::Map<Eigen::VectorXd>(y.data(), out).noalias() =
          w * activations_[l] + b;
    } else {
      activations_[l + 1].noalias() = w * activations_[l] + b;
      activations_[l + 1] = activations_[l + 1].array().tanh();
    }
  }
}

void Mlp::Backward(std::span<const double> dy, std::span<double> grad) const {
  REMPS_DCHECK(static_cast<int>(dy.size()) == output_dim());
  REMPS_DCHECK(grad.size() == params_.size());
  const int last = num_layers() - 1;
  deltas_[last] = Eigen::Map<const Eigen::VectorXd>(dy.data(), dy.size());
  for (int l = last; l >= 0; --l) {
    const int in = widths_[l], out = widths_[l + 1];
    Eigen::Map<RowMajorMatrix> gw(grad.data() + WeightOffset(l), out, in);
    Eigen::Map<Eigen::VectorXd> gb(grad.data() + BiasOffset(l), out);
    gw.noalias() += deltas_[l] * activations_[l].transpose();
    gb += deltas_[l];
    if (l > 0) {
      Eigen::Map<const RowMajorMatrix> w(params_.data() + WeightOffset(l), out,
                                         in);
      deltas_[l - 1].noalias() = w.transpose() * deltas_[l];
      deltas_[l - 1].array() *= 1.0 - activations_[l].array().square();
    }
  }
}

}  // namespace remps
