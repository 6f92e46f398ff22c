// Fitting a GaussianMlpModel by maximum likelihood (spec §2, thesis §4.2.3):
// the data set is split into a training and a held-out part, inputs and
// targets are standardised on the training part, and Adam
// (common/math/adam.h) ascends the mean log-likelihood over minibatches. The
// parameters with the best held-out log-likelihood are kept (early stopping).
//
// Log-likelihoods are per transition, in nats, in the units of the state (the
// density of s', not of the standardised target), so they compare directly
// with an exact model's (MeanLogLikelihood()).

#ifndef REMPS_COMMON_MODEL_MODEL_FITTING_H_
#define REMPS_COMMON_MODEL_MODEL_FITTING_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/model/gaussian_mlp_model.h"

namespace remps {

// n transitions (s, a, s') and the configuration ω each was drawn under, as
// row-major arrays.
struct ModelDataset {
  int state_dim = 0, action_dim = 0, configuration_dim = 0;
  std::vector<double> states, actions, next_states, omegas;

  size_t size() const {
    return state_dim > 0 ? states.size() / static_cast<size_t>(state_dim) : 0;
  }
  void Append(std::span<const double> s, std::span<const double> a,
              std::span<const double> s_next, std::span<const double> omega);
  // Appends every transition of `other`, whose dims must match.
  void Extend(const ModelDataset& other);
};

// Fails, naming the first problem, unless the dims are positive, the arrays
// have the lengths they imply and every value is finite.
Status ValidateDataset(const ModelDataset& data);

struct FitProgress {
  int epoch = 0, epochs = 0;
  double train_log_likelihood = 0, held_out_log_likelihood = 0;
};

struct FitOptions {
  model::ModelInput input = model::MODEL_INPUT_STATE_ACTION_CONFIGURATION;
  std::vector<int> hidden = {32};
  int epochs = 40;
  int batch_size = 256;
  double learning_rate = 3e-3;
  double held_out_fraction = 0.1;  // in (0, 1)
  uint64_t seed = 1;
  double min_log_variance = -15, max_log_variance = 2;
  std::function<void(const FitProgress&)> progress;  // after each epoch
};

struct FitStats {
  double train_log_likelihood = 0, held_out_log_likelihood = 0;
  size_t train_transitions = 0, held_out_transitions = 0;
  int best_epoch = 0;
};

struct FittedModel {
  GaussianMlpModel model;
  FitStats stats;
};

// Fails on invalid data (ValidateDataset), fewer than 20 transitions, or
// options out of range.
Result<FittedModel> FitGaussianMlpModel(const ModelDataset& data,
                                        const FitOptions& options);

// A refit: `start` trained further on `train`, its standardisation and shape
// kept so that the warm start stays valid, for `epochs` passes of minibatch
// Adam. The parameters with the best log-likelihood on `held_out` are kept,
// the start's own among them, so a refit never makes the held-out figure
// worse; epochs = 0 evaluates only.
struct RefitOptions {
  int epochs = 3;
  int batch_size = 256;
  double learning_rate = 1e-3;
  uint64_t seed = 1;
};

struct RefitStats {
  double start_held_out_log_likelihood = 0;  // of `start`
  double held_out_log_likelihood = 0;        // of the result
  int best_epoch = 0;                        // 0: the start was kept
};

struct RefittedModel {
  GaussianMlpModel model;
  RefitStats stats;
};

// Fails on invalid data, dims that differ from the model's, an empty held-out
// set, a training set that is empty while epochs > 0, options out of range, or
// a diverging fit.
Result<RefittedModel> RefitGaussianMlpModel(const GaussianMlpModel& start,
                                            const ModelDataset& train,
                                            const ModelDataset& held_out,
                                            const RefitOptions& options);

// The fitting objective on `rows` of `data`: the mean log-likelihood and,
// when `gradient` is given, its gradient in model.network_params(). Exposed for
// tests. Preconditions: the dims match; rows are in range.
double BatchLogLikelihood(const GaussianMlpModel& model,
                          const ModelDataset& data,
                          std::span<const size_t> rows,
                          std::vector<double>* gradient);

// Mean log P_ω(s'|s, a) per transition of any model over `data`. Fails on
// invalid or empty data or dims that differ from the model's.
Result<double> MeanLogLikelihood(const TransitionModel& model,
                                 const ModelDataset& data);

// The mean ω-score ∂/∂ω log P_ω(s'|s, a) per transition, one value per
// configuration dimension. For data drawn from the model itself its
// expectation is zero, so a clearly non-zero mean on data of the environment
// measures the bias a learned model puts into likelihood-ratio gradients.
// Fails as MeanLogLikelihood() does.
Result<std::vector<double>> MeanOmegaScore(const TransitionModel& model,
                                           const ModelDataset& data);

// MeanOmegaScore() with the standard error of each mean (the transitions'
// sample spread over √n; transitions of one episode are correlated, so it may
// understate the mean's uncertainty).
struct OmegaScoreSummary {
  std::vector<double> mean, standard_error;
};
Result<OmegaScoreSummary> SummariseOmegaScore(const TransitionModel& model,
                                              const ModelDataset& data);

// How far from 0, in standard errors, a dimension's mean ω-score may be
// before the model is called biased in ω.
inline constexpr double kOmegaBiasStandardErrors = 3;

// A plain warning when some dimension's mean ω-score is more than
// kOmegaBiasStandardErrors from 0 — the model would bias ω's
// likelihood-ratio gradient — naming the dimension (`names[d]`, or "ω_d")
// and what to do; nothing otherwise.
std::optional<std::string> OmegaBiasWarning(
    const OmegaScoreSummary& score, const std::vector<std::string>& names);

}  // namespace remps

#endif  // REMPS_COMMON_MODEL_MODEL_FITTING_H_
