// A learned transition model: a diagonal Gaussian over the state change,
//
//   s' − s = δ_mean + δ_std ⊙ z,   z ~ N(μ(x), diag σ²(x)),
//
// with μ and log σ² two MLPs (common/math/mlp.h) of the standardised network
// input x, which is (s, F = ±ω) for the cart-pole (spec §2) or (s, a, ω) in
// general. log σ² is soft-clipped to [min_log_variance, max_log_variance] so
// that a fitted model never claims a vanishing or an exploding spread. It
// implements TransitionModel, so the REMPS projections and G(PO)MDP use it
// exactly as they use an exact model; the ω-gradient flows through the
// networks' inputs.
//
// Fitted by common/model/model_fitting.h; stored as idl/model.proto. Const
// methods use thread-local scratch, so one model may serve several threads.

#ifndef REMPS_COMMON_MODEL_GAUSSIAN_MLP_MODEL_H_
#define REMPS_COMMON_MODEL_GAUSSIAN_MLP_MODEL_H_

#include <filesystem>
#include <vector>

#include "common/base/status.h"
#include "common/math/mlp.h"
#include "common/model/transition_model.h"
#include "model.pb.h"

namespace remps {

struct GaussianMlpModelShape {
  int state_dim = 0, action_dim = 0, configuration_dim = 0;
  model::ModelInput input = model::MODEL_INPUT_STATE_ACTION_CONFIGURATION;
  std::vector<int> hidden = {32};  // of each of the two networks
  double min_log_variance = -15, max_log_variance = 2;
};

class GaussianMlpModel final : public TransitionModel {
 public:
  // A model with identity standardisation and zero networks. Fails on
  // non-positive dims, bad widths, min ≥ max, or the force input without one
  // action and one configuration dimension.
  static Result<GaussianMlpModel> Create(const GaussianMlpModelShape& shape);
  // Validates every size and value of a stored model.
  static Result<GaussianMlpModel> FromProto(
      const model::GaussianMlpModelProto& proto);
  model::GaussianMlpModelProto ToProto() const;
  static Result<GaussianMlpModel> Load(const std::filesystem::path& path);
  // Writes ToProto() with `report` fields set by the caller; atomic.
  Status Save(const std::filesystem::path& path) const;

  int state_dim() const override { return shape_.state_dim; }
  int action_dim() const override { return shape_.action_dim; }
  int configuration_dim() const override { return shape_.configuration_dim; }
  const GaussianMlpModelShape& shape() const { return shape_; }

  double LogDensity(std::span<const double> s, std::span<const double> a,
                    std::span<const double> s_next,
                    std::span<const double> omega) const override;
  double LogDensityGradient(std::span<const double> s,
                            std::span<const double> a,
                            std::span<const double> s_next,
                            std::span<const double> omega,
                            std::span<double> grad_omega) const override;
  // Precomputes each sample's target and the state part of both networks'
  // first layer, so an evaluation under another (a, ω) costs the rest only.
  std::unique_ptr<PreparedTransitions> Prepare(
      std::span<const double> states, std::span<const double> next_states,
      size_t n) const override;

  // The predicted distribution of s': its mean and its per-component std.
  void Predict(std::span<const double> s, std::span<const double> a,
               std::span<const double> omega, std::span<double> mean,
               std::span<double> std) const;

  // ---- for the fitter
  // Width of the network input: state_dim plus the (a, ω) features.
  int input_dim() const { return mean_.input_dim(); }
  // The unstandardised network input of (s, a, ω).
  void Features(std::span<const double> s, std::span<const double> a,
                std::span<const double> omega, std::span<double> x) const;
  // Fails unless the sizes match and every std is positive and finite.
  Status SetStandardisation(std::vector<double> input_mean,
                            std::vector<double> input_std,
                            std::vector<double> delta_mean,
                            std::vector<double> delta_std);
  const std::vector<double>& input_mean() const { return input_mean_; }
  const std::vector<double>& input_std() const { return input_std_; }
  const std::vector<double>& delta_mean() const { return delta_mean_; }
  const std::vector<double>& delta_std() const { return delta_std_; }
  const Mlp& mean_network() const { return mean_; }
  const Mlp& log_variance_network() const { return log_variance_; }
  // Both networks' parameters, mean first.
  std::vector<double> network_params() const;
  // Precondition: size = mean + log-variance parameter counts.
  void SetNetworkParams(std::span<const double> params);
  void InitRandom(Rng& rng);
  // The clipped log-variance of a raw network output, and its derivative.
  double ClipLogVariance(double raw, double* derivative) const;

  // Fit statistics carried into the stored model (idl/model.proto 15–18).
  struct FitRecord {
    double train_log_likelihood = 0, held_out_log_likelihood = 0;
    uint64_t train_transitions = 0, held_out_transitions = 0;
  };
  void set_fit_record(const FitRecord& record) { fit_record_ = record; }
  const FitRecord& fit_record() const { return fit_record_; }

 private:
  GaussianMlpModel(GaussianMlpModelShape shape, Mlp mean, Mlp log_variance);

  // The unstandardised (a, ω) part of the network input (after the state).
  void ActionConfigurationFeatures(std::span<const double> a,
                                   std::span<const double> omega,
                                   std::span<double> features) const;
  // The state part of both networks' first-layer pre-activation (W₀ on the
  // standardised state, plus b₀) and the standardised target of (s, s').
  void StatePart(std::span<const double> s, std::span<const double> s_next,
                 std::span<double> base_mean,
                 std::span<double> base_log_variance,
                 std::span<double> target) const;
  // log P from StatePart()'s results and the (a, ω) features; ∂/∂ω into
  // grad_omega unless it is empty.
  double FromStatePart(std::span<const double> base_mean,
                       std::span<const double> base_log_variance,
                       std::span<const double> target,
                       std::span<const double> a, std::span<const double> omega,
                       std::span<double> grad_omega) const;

  GaussianMlpModelShape shape_;
  Mlp mean_, log_variance_;
  std::vector<double> input_mean_, input_std_, delta_mean_, delta_std_;
  double log_std_sum_ = 0;  // Σ log delta_std: the density's change of units
  FitRecord fit_record_;

  friend class PreparedGaussianMlp;
};

}  // namespace remps

#endif  // REMPS_COMMON_MODEL_GAUSSIAN_MLP_MODEL_H_
