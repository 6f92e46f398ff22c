// A small multilayer perceptron: tanh hidden layers and a linear output layer,
// with all parameters in one flat vector so that optimisers (NLopt, Adam) and
// the wire see one θ. With no hidden layers it is an affine map y = W x + b.
//
// Parameter layout, layer by layer: W_l (out × in, row-major), then b_l (out).
//
// Forward() keeps the activations of its last call so that Backward() can
// compute gradients without recomputing them; an Mlp is therefore not
// thread-safe. Copy it (it is a value type) to use it on another thread, or
// use the overloads that take a caller-owned workspace, which leave the Mlp
// untouched and may run concurrently on one network (a transition model shared
// by a projection's threads). The batched methods evaluate many inputs at once
// (columns of a matrix), for fitting.

#ifndef REMPS_COMMON_MATH_MLP_H_
#define REMPS_COMMON_MATH_MLP_H_

#include <Eigen/Core>
#include <span>
#include <vector>

#include "common/base/random.h"
#include "common/base/status.h"

namespace remps {

// Scratch of one evaluation: the input of every layer and the back-propagated
// deltas. Sized by the Mlp on first use.
struct MlpWorkspace {
  std::vector<Eigen::VectorXd> activations, deltas;
};

// Scratch of one batched evaluation (columns are samples).
struct MlpBatchWorkspace {
  std::vector<Eigen::MatrixXd> activations, deltas;
};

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

  // y = f(x), keeping the activations in `ws` instead of the Mlp.
  void Forward(std::span<const double> x, std::span<double> y,
               MlpWorkspace& ws) const;
  // y = f(x) given z = W₀x + b₀, the first layer's pre-activation (width
  // first_width()), for callers that keep part of W₀x fixed over many
  // evaluations.
  void ForwardFromFirstPreActivation(std::span<const double> z,
                                     std::span<double> y,
                                     MlpWorkspace& ws) const;
  // (∂y/∂z)ᵀ dy for the z of the last Forward* on `ws` (dz: first_width()).
  void FirstPreActivationGradient(std::span<const double> dy, MlpWorkspace& ws,
                                  std::span<double> dz) const;
  // (∂y/∂x)ᵀ dy for the x of the last Forward on `ws` (dx: input_dim()).
  void InputGradient(std::span<const double> dy, MlpWorkspace& ws,
                     std::span<double> dx) const;

  // Width of the first layer's output (the first hidden layer, or the output
  // for an affine network).
  int first_width() const { return widths_[1]; }
  // Layer l's weights (out × in, row-major) and bias: views of params().
  std::span<const double> weights(int layer) const {
    return {params_.data() + WeightOffset(layer),
            static_cast<size_t>(widths_[layer + 1] * widths_[layer])};
  }
  std::span<const double> bias(int layer) const {
    return {params_.data() + BiasOffset(layer),
            static_cast<size_t>(widths_[layer + 1])};
  }

  // Y = f(X) column by column (X: input_dim × n; Y resized to output_dim × n).
  void ForwardBatch(const Eigen::MatrixXd& x, Eigen::MatrixXd& y,
                    MlpBatchWorkspace& ws) const;
  // The batched ForwardFromFirstPreActivation(): Y = f given Z = W₀X + b₀
  // (first_width() × n), keeping the activations in `ws`.
  void ForwardBatchFromFirstPreActivation(const Eigen::MatrixXd& z,
                                          Eigen::MatrixXd& y,
                                          MlpBatchWorkspace& ws) const;
  // (∂y/∂z)ᵀ dY column by column (dZ: first_width() × n), for the Z of the
  // last ForwardBatchFromFirstPreActivation on `ws`.
  void FirstPreActivationGradientBatch(const Eigen::MatrixXd& dy,
                                       MlpBatchWorkspace& ws,
                                       Eigen::MatrixXd& dz) const;
  // Adds Σ_j (∂y_j/∂θ)ᵀ dY_j to `grad`, for the X of the last ForwardBatch on
  // `ws`. dY: output_dim × n.
  void BackwardBatch(const Eigen::MatrixXd& dy, MlpBatchWorkspace& ws,
                     std::span<double> grad) const;

 private:
  explicit Mlp(std::vector<int> widths);

  int WeightOffset(int layer) const { return offsets_[layer]; }
  int BiasOffset(int layer) const {
    return offsets_[layer] + widths_[layer + 1] * widths_[layer];
  }

  std::vector<int> widths_;   // input, hidden..., output
  std::vector<int> offsets_;  // start of each layer's parameters
  std::vector<double> params_;
  // Runs layers `first` … of the network on ws.activations[first], the
  // rest of a forward pass.
  void ForwardLayers(int first, std::span<double> y, MlpWorkspace& ws) const;
  // The same for a batch, from ws.activations[first].
  void ForwardBatchLayers(int first, Eigen::MatrixXd& y,
                          MlpBatchWorkspace& ws) const;
  void Reserve(MlpWorkspace& ws) const;

  // The workspace of Forward()/Backward() without one: ws_.activations[l] is
  // the input of layer l (activations[0] = x).
  mutable MlpWorkspace ws_;
};

}  // namespace remps

#endif  // REMPS_COMMON_MATH_MLP_H_
