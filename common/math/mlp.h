// A small multilayer perceptron: tanh hidden layers and a linear output layer,
// with all parameters in one flat vector so that optimisers (NLopt, Adam) and
// the wire see one θ. With no hidden layers it is an affine map y = W x + b.
//
// Parameter layout, layer by layer: W_l (out × in, row-major), then b_l (out).
//
// Forward() keeps the activations of its last call so that Backward() can
// compute gradients without recomputing them; an Mlp is therefore not
// thread-safe. Copy it (it is a value type) to use it on another thread.

#ifndef REMPS_COMMON_MATH_MLP_H_
#define REMPS_COMMON_MATH_MLP_H_

#include <Eigen/Core>
#include <span>
#include <vector>

#include "common/base/random.h"
#include "common/base/status.h"

namespace remps {

class Mlp {
 public:
  // Fails if a width is zero or the network would have no parameters.
  static Result<Mlp> Create(int input_dim,
                            const std::vector<int>& hidden_widths,
                            int output_dim);

  int input_dim() const { return widths_.front(); }
  int output_dim() const { return widths_.back(); }
  int num_layers() const { return static_cast<int>(widths_.size()) - 1; }
  int num_params() const { return static_cast<int>(params_.size()); }

  std::span<const double> params() const {
    return {params_.data(), params_.size()};
  }
  // Precondition: theta.size() == num_params().
  void SetParams(std::span<const double> theta);

  // Weights ~ N(0, scale² / fan_in), biases zero. scale = 0 gives the zero
  // network.
  void InitRandom(Rng& rng, double scale);

  // y = f(x). Preconditions: x.size() == input_dim(), y.size() == output_dim().
  void Forward(std::span<const double> x, std::span<double> y) const;

  // Adds (∂y/∂θ)ᵀ dy to `grad` (size num_params()), for the input of the last
  // Forward().
  void Backward(std::span<const double> dy, std::span<double> grad) const;

 private:
  explicit Mlp(std::vector<int> widths);

  int WeightOffset(int layer) const { return offsets_[layer]; }
  int BiasOffset(int layer) const {
    return offsets_[layer] + widths_[layer + 1] * widths_[layer];
  }

  std::vector<int> widths_;   // input, hidden..., output
  std::vector<int> offsets_;  // start of each layer's parameters
  std::vector<double> params_;
  // activations_[l] is the input of layer l (activations_[0] = x).
  mutable std::vector<Eigen::VectorXd> activations_;
  mutable std::vector<Eigen::VectorXd> deltas_;
};

}  // namespace remps

#endif  // REMPS_COMMON_MATH_MLP_H_
