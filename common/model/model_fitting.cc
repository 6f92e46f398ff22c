#include "common/model/model_fitting.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>
#include <string>

#include "common/math/adam.h"

namespace remps {
namespace {

const double kLog2Pi = std::log(2 * std::numbers::pi);
constexpr size_t kMinTransitions = 20;
constexpr size_t kEvaluationChunk = 4096;

void Shuffle(std::vector<size_t>& v, Rng& rng) {
  for (size_t i = v.size(); i > 1; --i) {
    const size_t j = std::min(static_cast<size_t>(rng.Uniform() * i), i - 1);
    std::swap(v[i - 1], v[j]);
  }
}

std::span<const double> Row(const std::vector<double>& a, size_t i, int dim) {
  return {a.data() + i * dim, static_cast<size_t>(dim)};
}

// Mean and std of each column of the rows' values; a constant column gets
// std 1 (standardising it would divide by zero and it carries no signal).
void Moments(const std::vector<std::vector<double>>& rows, size_t dim,
             std::vector<double>& mean, std::vector<double>& std) {
  mean.assign(dim, 0.0);
  std.assign(dim, 0.0);
  for (const auto& r : rows)
    for (size_t k = 0; k < dim; ++k) mean[k] += r[k];
  for (double& m : mean) m /= static_cast<double>(rows.size());
  for (const auto& r : rows)
    for (size_t k = 0; k < dim; ++k)
      std[k] += (r[k] - mean[k]) * (r[k] - mean[k]);
  for (size_t k = 0; k < dim; ++k) {
    std[k] = std::sqrt(std[k] / static_cast<double>(rows.size()));
    if (!(std[k] > 1e-12 * (1 + std::abs(mean[k])))) std[k] = 1.0;
  }
}

Status Standardise(GaussianMlpModel& model, const ModelDataset& data,
                   std::span<const size_t> rows) {
  const int in = model.input_dim(), sd = data.state_dim;
  std::vector<std::vector<double>> inputs, deltas;
  inputs.reserve(rows.size());
  deltas.reserve(rows.size());
  for (size_t i : rows) {
    std::vector<double> x(in), delta(sd);
    model.Features(Row(data.states, i, sd),
                   Row(data.actions, i, data.action_dim),
                   Row(data.omegas, i, data.configuration_dim), x);
    for (int d = 0; d < sd; ++d)
      delta[d] = data.next_states[i * sd + d] - data.states[i * sd + d];
    inputs.push_back(std::move(x));
    deltas.push_back(std::move(delta));
  }
  std::vector<double> input_mean, input_std, delta_mean, delta_std;
  Moments(inputs, in, input_mean, input_std);
  Moments(deltas, sd, delta_mean, delta_std);
  return model.SetStandardisation(std::move(input_mean), std::move(input_std),
                                  std::move(delta_mean), std::move(delta_std));
}

// Mean log-likelihood over `rows`, in chunks (no gradient).
double ChunkedLogLikelihood(const GaussianMlpModel& model,
                            const ModelDataset& data,
                            std::span<const size_t> rows) {
  double sum = 0;
  for (size_t begin = 0; begin < rows.size(); begin += kEvaluationChunk) {
    const auto chunk =
        rows.subspan(begin, std::min(kEvaluationChunk, rows.size() - begin));
    sum += BatchLogLikelihood(model, data, chunk, nullptr) * chunk.size();
  }
  return sum / static_cast<double>(rows.size());
}

// Rows of a data set, for the training loop.
struct Rows {
  const ModelDataset& data;
  std::vector<size_t> rows;
};

struct EpochOptions {
  int epochs = 1, batch_size = 256;
  double learning_rate = 1e-3;
  // Whether the parameters `model` starts with compete for the best held-out
  // figure (a refit) or are a random start that any epoch beats (a fit).
  bool keep_start = false;
  std::function<void(const FitProgress&)> progress;
};

struct EpochsOutcome {
  double held_out_log_likelihood = 0, start_held_out_log_likelihood = 0;
  int best_epoch = 0;
};

// Minibatch Adam on `train` for options.epochs passes; leaves `model` with the
// parameters of the best held-out log-likelihood.
Result<EpochsOutcome> TrainEpochs(GaussianMlpModel& model, Rows train,
                                  const Rows& held_out,
                                  const EpochOptions& options, Rng& rng) {
  std::vector<double> params = model.network_params(), best = params, gradient;
  Adam adam(static_cast<int>(params.size()),
            {.learning_rate = options.learning_rate});
  EpochsOutcome outcome;
  outcome.start_held_out_log_likelihood =
      ChunkedLogLikelihood(model, held_out.data, held_out.rows);
  outcome.held_out_log_likelihood = outcome.start_held_out_log_likelihood;
  const size_t batch = static_cast<size_t>(options.batch_size);
  for (int epoch = 1; epoch <= options.epochs; ++epoch) {
    Shuffle(train.rows, rng);
    double epoch_sum = 0;
    for (size_t begin = 0; begin < train.rows.size(); begin += batch) {
      const auto rows =
          std::span<const size_t>(train.rows)
              .subspan(begin, std::min(batch, train.rows.size() - begin));
      const double ll = BatchLogLikelihood(model, train.data, rows, &gradient);
      if (!std::isfinite(ll) ||
          !std::all_of(gradient.begin(), gradient.end(),
                       [](double g) { return std::isfinite(g); })) {
        return MakeError(ErrorCode::kNumerical,
                         "fit: the log-likelihood diverged in epoch " +
                             std::to_string(epoch) +
                             " (lower the learning rate)");
      }
      epoch_sum += ll * rows.size();
      adam.AscentStep(gradient, params);
      model.SetNetworkParams(params);
    }
    const double held_ll =
        ChunkedLogLikelihood(model, held_out.data, held_out.rows);
    const bool first = outcome.best_epoch == 0 && !options.keep_start;
    if (held_ll > outcome.held_out_log_likelihood || first) {
      outcome.held_out_log_likelihood = held_ll;
      outcome.best_epoch = epoch;
      best = params;
    }
    if (options.progress) {
      options.progress({.epoch = epoch,
                        .epochs = options.epochs,
                        .train_log_likelihood = epoch_sum / train.rows.size(),
                        .held_out_log_likelihood = held_ll});
    }
  }
  model.SetNetworkParams(best);
  return outcome;
}

std::vector<size_t> AllRows(const ModelDataset& data) {
  std::vector<size_t> rows(data.size());
  std::iota(rows.begin(), rows.end(), size_t{0});
  return rows;
}

}  // namespace

void ModelDataset::Append(std::span<const double> s, std::span<const double> a,
                          std::span<const double> s_next,
                          std::span<const double> omega) {
  states.insert(states.end(), s.begin(), s.end());
  actions.insert(actions.end(), a.begin(), a.end());
  next_states.insert(next_states.end(), s_next.begin(), s_next.end());
  omegas.insert(omegas.end(), omega.begin(), omega.end());
}

void ModelDataset::Extend(const ModelDataset& other) {
  states.insert(states.end(), other.states.begin(), other.states.end());
  actions.insert(actions.end(), other.actions.begin(), other.actions.end());
  next_states.insert(next_states.end(), other.next_states.begin(),
                     other.next_states.end());
  omegas.insert(omegas.end(), other.omegas.begin(), other.omegas.end());
}

Status ValidateDataset(const ModelDataset& data) {
  if (data.state_dim <= 0 || data.action_dim <= 0 ||
      data.configuration_dim <= 0) {
    return InvalidArgumentError(
        "data set: state, action and configuration dims must be positive");
  }
  const size_t n = data.size();
  if (n == 0) return InvalidArgumentError("data set: no transitions");
  if (data.states.size() != n * data.state_dim ||
      data.next_states.size() != n * data.state_dim ||
      data.actions.size() != n * data.action_dim ||
      data.omegas.size() != n * data.configuration_dim) {
    return InvalidArgumentError(
        "data set: the state, next-state, action and configuration arrays do "
        "not all hold " +
        std::to_string(n) + " transitions");
  }
  const auto check = [&](const std::vector<double>& v, int dim,
                         const char* name) -> Status {
    for (size_t k = 0; k < v.size(); ++k) {
      if (!std::isfinite(v[k])) {
        return InvalidArgumentError("data set: transition " +
                                    std::to_string(k / dim) + " has a " + name +
                                    " that is not finite");
      }
    }
    return OkStatus();
  };
  REMPS_RETURN_IF_ERROR(check(data.states, data.state_dim, "state"));
  REMPS_RETURN_IF_ERROR(check(data.actions, data.action_dim, "action"));
  REMPS_RETURN_IF_ERROR(check(data.next_states, data.state_dim, "next state"));
  REMPS_RETURN_IF_ERROR(
      check(data.omegas, data.configuration_dim, "configuration"));
  return OkStatus();
}

double BatchLogLikelihood(const GaussianMlpModel& model,
                          const ModelDataset& data,
                          std::span<const size_t> rows,
                          std::vector<double>* gradient) {
  const int in = model.input_dim(), sd = data.state_dim;
  const Eigen::Index b = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd x(in, b), target(sd, b), mean, raw_log_variance;
  std::vector<double> features(in);
  for (Eigen::Index j = 0; j < b; ++j) {
    const size_t i = rows[j];
    model.Features(Row(data.states, i, sd),
                   Row(data.actions, i, data.action_dim),
                   Row(data.omegas, i, data.configuration_dim), features);
    for (int k = 0; k < in; ++k)
      x(k, j) = (features[k] - model.input_mean()[k]) / model.input_std()[k];
    for (int d = 0; d < sd; ++d) {
      target(d, j) = (data.next_states[i * sd + d] - data.states[i * sd + d] -
                      model.delta_mean()[d]) /
                     model.delta_std()[d];
    }
  }
  MlpBatchWorkspace mean_ws, log_variance_ws;
  model.mean_network().ForwardBatch(x, mean, mean_ws);
  model.log_variance_network().ForwardBatch(x, raw_log_variance,
                                            log_variance_ws);
  Eigen::MatrixXd d_mean(sd, b), d_log_variance(sd, b);
  double sum = 0;
  for (Eigen::Index j = 0; j < b; ++j) {
    for (int d = 0; d < sd; ++d) {
      double clip_derivative = 0;
      const double l =
          model.ClipLogVariance(raw_log_variance(d, j), &clip_derivative);
      const double precision = std::exp(-l);
      const double e = target(d, j) - mean(d, j);
      sum -= 0.5 * (kLog2Pi + l + e * e * precision);
      d_mean(d, j) = e * precision / b;
      d_log_variance(d, j) =
          (-0.5 + 0.5 * e * e * precision) * clip_derivative / b;
    }
  }
  if (gradient) {
    const size_t m = model.mean_network().num_params();
    gradient->assign(m + model.log_variance_network().num_params(), 0.0);
    model.mean_network().BackwardBatch(d_mean, mean_ws,
                                       std::span(*gradient).first(m));
    model.log_variance_network().BackwardBatch(d_log_variance, log_variance_ws,
                                               std::span(*gradient).subspan(m));
  }
  double log_std_sum = 0;
  for (double s : model.delta_std()) log_std_sum += std::log(s);
  return sum / b - log_std_sum;
}

Result<FittedModel> FitGaussianMlpModel(const ModelDataset& data,
                                        const FitOptions& options) {
  REMPS_RETURN_IF_ERROR(ValidateDataset(data));
  const size_t n = data.size();
  if (n < kMinTransitions) {
    return InvalidArgumentError("data set: " + std::to_string(n) +
                                " transitions; fitting needs at least " +
                                std::to_string(kMinTransitions));
  }
  if (options.epochs < 1 || options.batch_size < 1 ||
      !(options.learning_rate > 0) || !(options.held_out_fraction > 0) ||
      !(options.held_out_fraction < 1)) {
    return InvalidArgumentError(
        "fit: epochs and batch size must be positive, the learning rate "
        "positive and the held-out fraction in (0, 1)");
  }
  REMPS_ASSIGN_OR_RETURN(
      GaussianMlpModel model,
      GaussianMlpModel::Create({.state_dim = data.state_dim,
                                .action_dim = data.action_dim,
                                .configuration_dim = data.configuration_dim,
                                .input = options.input,
                                .hidden = options.hidden,
                                .min_log_variance = options.min_log_variance,
                                .max_log_variance = options.max_log_variance}));
  Rng rng(options.seed);
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  Shuffle(order, rng);
  const size_t held = std::clamp<size_t>(
      static_cast<size_t>(std::lround(options.held_out_fraction * n)), 1,
      n - 1);
  std::vector<size_t> train(order.begin(), order.end() - held);
  std::vector<size_t> held_out(order.end() - held, order.end());
  REMPS_RETURN_IF_ERROR(Standardise(model, data, train));
  model.InitRandom(rng);

  FitStats report{.train_transitions = train.size(),
                  .held_out_transitions = held_out.size()};
  REMPS_ASSIGN_OR_RETURN(
      const EpochsOutcome trained,
      TrainEpochs(model, {data, train}, {data, std::move(held_out)},
                  {.epochs = options.epochs,
                   .batch_size = options.batch_size,
                   .learning_rate = options.learning_rate,
                   .keep_start = false,
                   .progress = options.progress},
                  rng));
  report.held_out_log_likelihood = trained.held_out_log_likelihood;
  report.best_epoch = trained.best_epoch;
  report.train_log_likelihood = ChunkedLogLikelihood(model, data, train);
  model.set_fit_record(
      {.train_log_likelihood = report.train_log_likelihood,
       .held_out_log_likelihood = report.held_out_log_likelihood,
       .train_transitions = report.train_transitions,
       .held_out_transitions = report.held_out_transitions});
  return FittedModel{std::move(model), report};
}

namespace {

Status CheckDims(const GaussianMlpModel& model, const ModelDataset& data,
                 const char* what) {
  if (model.state_dim() != data.state_dim ||
      model.action_dim() != data.action_dim ||
      model.configuration_dim() != data.configuration_dim) {
    return InvalidArgumentError(std::string("refit: the ") + what +
                                " set's dims differ from the model's");
  }
  return OkStatus();
}

}  // namespace

Result<RefittedModel> RefitGaussianMlpModel(const GaussianMlpModel& start,
                                            const ModelDataset& train,
                                            const ModelDataset& held_out,
                                            const RefitOptions& options) {
  if (options.epochs < 0 || options.batch_size < 1 ||
      !(options.learning_rate > 0)) {
    return InvalidArgumentError(
        "refit: epochs must be at least 0, the batch size and the learning "
        "rate positive");
  }
  REMPS_RETURN_IF_ERROR(ValidateDataset(held_out));
  REMPS_RETURN_IF_ERROR(CheckDims(start, held_out, "held-out"));
  if (options.epochs > 0) {
    REMPS_RETURN_IF_ERROR(ValidateDataset(train));
    REMPS_RETURN_IF_ERROR(CheckDims(start, train, "training"));
  }
  GaussianMlpModel model = start;
  Rng rng(options.seed);
  REMPS_ASSIGN_OR_RETURN(
      const EpochsOutcome trained,
      TrainEpochs(
          model,
          {train, options.epochs > 0 ? AllRows(train) : std::vector<size_t>{}},
          {held_out, AllRows(held_out)},
          {.epochs = options.epochs,
           .batch_size = options.batch_size,
           .learning_rate = options.learning_rate,
           .keep_start = true},
          rng));
  GaussianMlpModel::FitRecord record = start.fit_record();
  record.held_out_log_likelihood = trained.held_out_log_likelihood;
  record.held_out_transitions = held_out.size();
  if (options.epochs > 0) record.train_transitions = train.size();
  model.set_fit_record(record);
  return RefittedModel{
      std::move(model),
      {.start_held_out_log_likelihood = trained.start_held_out_log_likelihood,
       .held_out_log_likelihood = trained.held_out_log_likelihood,
       .best_epoch = trained.best_epoch}};
}

namespace {

// The checks MeanLogLikelihood() and MeanOmegaScore() share.
Status CheckDataFitsModel(const TransitionModel& model,
                          const ModelDataset& data) {
  REMPS_RETURN_IF_ERROR(ValidateDataset(data));
  if (model.state_dim() != data.state_dim ||
      model.action_dim() != data.action_dim ||
      model.configuration_dim() != data.configuration_dim) {
    return InvalidArgumentError("data set dims differ from the model's");
  }
  return OkStatus();
}

}  // namespace

Result<double> MeanLogLikelihood(const TransitionModel& model,
                                 const ModelDataset& data) {
  REMPS_RETURN_IF_ERROR(CheckDataFitsModel(model, data));
  double sum = 0;
  for (size_t i = 0; i < data.size(); ++i) {
    sum += model.LogDensity(Row(data.states, i, data.state_dim),
                            Row(data.actions, i, data.action_dim),
                            Row(data.next_states, i, data.state_dim),
                            Row(data.omegas, i, data.configuration_dim));
  }
  return sum / static_cast<double>(data.size());
}

Result<std::vector<double>> MeanOmegaScore(const TransitionModel& model,
                                           const ModelDataset& data) {
  REMPS_RETURN_IF_ERROR(CheckDataFitsModel(model, data));
  std::vector<double> mean(data.configuration_dim, 0.0),
      grad(data.configuration_dim);
  for (size_t i = 0; i < data.size(); ++i) {
    model.LogDensityGradient(Row(data.states, i, data.state_dim),
                             Row(data.actions, i, data.action_dim),
                             Row(data.next_states, i, data.state_dim),
                             Row(data.omegas, i, data.configuration_dim), grad);
    for (int k = 0; k < data.configuration_dim; ++k) mean[k] += grad[k];
  }
  for (double& m : mean) m /= static_cast<double>(data.size());
  return mean;
}

Result<OmegaScoreSummary> SummariseOmegaScore(const TransitionModel& model,
                                              const ModelDataset& data) {
  REMPS_RETURN_IF_ERROR(CheckDataFitsModel(model, data));
  const int dim = data.configuration_dim;
  const double n = static_cast<double>(data.size());
  std::vector<double> sum(dim, 0.0), sum_sq(dim, 0.0), grad(dim);
  for (size_t i = 0; i < data.size(); ++i) {
    model.LogDensityGradient(Row(data.states, i, data.state_dim),
                             Row(data.actions, i, data.action_dim),
                             Row(data.next_states, i, data.state_dim),
                             Row(data.omegas, i, dim), grad);
    for (int k = 0; k < dim; ++k) {
      sum[k] += grad[k];
      sum_sq[k] += grad[k] * grad[k];
    }
  }
  OmegaScoreSummary summary{std::vector<double>(dim),
                            std::vector<double>(dim, 0.0)};
  for (int k = 0; k < dim; ++k) {
    summary.mean[k] = sum[k] / n;
    if (n > 1) {
      const double variance = std::max(
          0.0, (sum_sq[k] - n * summary.mean[k] * summary.mean[k]) / (n - 1));
      summary.standard_error[k] = std::sqrt(variance / n);
    }
  }
  return summary;
}

std::optional<std::string> OmegaBiasWarning(
    const OmegaScoreSummary& score, const std::vector<std::string>& names) {
  std::string biased;
  for (size_t d = 0; d < score.mean.size(); ++d) {
    const double se = score.standard_error[d];
    const double z = se > 0 ? std::abs(score.mean[d]) / se : 0;
    if (!(z > kOmegaBiasStandardErrors)) continue;
    char line[160];
    std::snprintf(line, sizeof line, "%s%s: %.4g (s.e. %.2g, %.0f s.e. from 0)",
                  biased.empty() ? "" : "; ",
                  d < names.size() && !names[d].empty()
                      ? names[d].c_str()
                      : ("omega_" + std::to_string(d)).c_str(),
                  score.mean[d], se, z);
    biased += line;
  }
  if (biased.empty()) return std::nullopt;
  return "the model is biased in omega: its mean omega-score (0 for an "
         "unbiased model) is " +
         biased +
         ". Steps on omega taken with it may go the wrong way. Fit on more "
         "data (remps collect --transitions), a bigger model (remps fit "
         "--hidden 64), refit it online (model.refit), or bound the "
         "configurator's steps (configurator.max_change)";
}

}  // namespace remps
