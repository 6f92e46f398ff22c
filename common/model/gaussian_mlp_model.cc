#include "common/model/gaussian_mlp_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "common/base/checksummed_file.h"
#include "common/base/file_io.h"

namespace remps {
namespace {

constexpr char kModelMagic[] = "REMPSMDL";

const double kLog2Pi = std::log(2 * std::numbers::pi);
constexpr uint32_t kFormatVersion = 1;

// softplus(x) = log(1 + e^x) and its derivative σ(x), from one exp.
double Softplus(double x, double* sigmoid) {
  const double e = std::exp(-std::abs(x));
  if (sigmoid) *sigmoid = x >= 0 ? 1 / (1 + e) : e / (1 + e);
  return std::log1p(e) + std::max(x, 0.0);
}

int FeatureCount(const GaussianMlpModelShape& shape) {
  return shape.input == model::MODEL_INPUT_STATE_FORCE
             ? 1
             : shape.action_dim + shape.configuration_dim;
}

bool AllFinite(std::span<const double> values) {
  return std::all_of(values.begin(), values.end(),
                     [](double v) { return std::isfinite(v); });
}

// Per-thread scratch of one evaluation.
struct Scratch {
  MlpWorkspace mean_ws, log_variance_ws;
  std::vector<double> x, features, base_mean, base_log_variance, target;
  std::vector<double> z_mean, z_log_variance, y_mean, y_log_variance;
  std::vector<double> dy_mean, dy_log_variance, dz_mean, dz_log_variance;
};

Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

// Per-thread scratch of one block evaluation: matrices with a column per
// sample.
struct BlockScratch {
  MlpBatchWorkspace mean_ws, log_variance_ws;
  Eigen::MatrixXd features, z_mean, z_log_variance, y_mean, y_log_variance;
  Eigen::MatrixXd dy_mean, dy_log_variance, dz_mean, dz_log_variance;
  Eigen::MatrixXd feature_gradient;
  Eigen::ArrayXd sign;
};

BlockScratch& ThreadBlockScratch() {
  thread_local BlockScratch scratch;
  return scratch;
}

// Softplus(x) = log(1 + e^x) and its derivative σ(x) over a block, from one
// exp and one log per entry (Eigen's vectorised ones; log(1 + e) for e ≤ 1
// errs by at most an ulp of 1 against log1p).
void SoftplusBlock(const Eigen::ArrayXXd& x, Eigen::ArrayXXd& value,
                   Eigen::ArrayXXd& sigmoid) {
  const Eigen::ArrayXXd e = (-x.abs()).exp();
  value = x.max(0.0) + (1.0 + e).log();
  const Eigen::ArrayXXd inverse = 1.0 / (1.0 + e);
  sigmoid.resize(x.rows(), x.cols());
  const Eigen::Index size = x.size();
  const double* __restrict px = x.data();
  const double* __restrict pe = e.data();
  const double* __restrict pi = inverse.data();
  double* __restrict ps = sigmoid.data();
  for (Eigen::Index k = 0; k < size; ++k)
    ps[k] = px[k] >= 0 ? pi[k] : pe[k] * pi[k];
}

Result<Mlp> MlpFromProto(const model::MlpProto& proto, int input_dim,
                         int output_dim, const std::string& name) {
  if (proto.widths_size() < 2 ||
      static_cast<int>(proto.widths(0)) != input_dim ||
      static_cast<int>(proto.widths(proto.widths_size() - 1)) != output_dim) {
    return InvalidArgumentError(name + ": widths do not run from " +
                                std::to_string(input_dim) + " to " +
                                std::to_string(output_dim));
  }
  std::vector<int> hidden(proto.widths().begin() + 1, proto.widths().end() - 1);
  REMPS_ASSIGN_OR_RETURN(Mlp mlp, Mlp::Create(input_dim, hidden, output_dim));
  if (proto.params_size() != mlp.num_params()) {
    return InvalidArgumentError(
        name + ": " + std::to_string(proto.params_size()) +
        " parameters, the widths need " + std::to_string(mlp.num_params()));
  }
  const std::vector<double> params(proto.params().begin(),
                                   proto.params().end());
  if (!AllFinite(params)) {
    return InvalidArgumentError(name + ": a parameter is not finite");
  }
  mlp.SetParams(params);
  return mlp;
}

void MlpToProto(const Mlp& mlp, const std::vector<int>& hidden,
                model::MlpProto& proto) {
  proto.add_widths(mlp.input_dim());
  for (int w : hidden) proto.add_widths(w);
  proto.add_widths(mlp.output_dim());
  proto.mutable_params()->Add(mlp.params().begin(), mlp.params().end());
}

}  // namespace

// ------------------------------------------------------------ construction

GaussianMlpModel::GaussianMlpModel(GaussianMlpModelShape shape, Mlp mean,
                                   Mlp log_variance)
    : shape_(std::move(shape)),
      mean_(std::move(mean)),
      log_variance_(std::move(log_variance)),
      input_mean_(mean_.input_dim(), 0.0),
      input_std_(mean_.input_dim(), 1.0),
      delta_mean_(shape_.state_dim, 0.0),
      delta_std_(shape_.state_dim, 1.0) {}

Result<GaussianMlpModel> GaussianMlpModel::Create(
    const GaussianMlpModelShape& shape) {
  if (shape.state_dim <= 0 || shape.action_dim <= 0 ||
      shape.configuration_dim <= 0) {
    return InvalidArgumentError(
        "model: state, action and configuration dims must be positive");
  }
  if (shape.input == model::MODEL_INPUT_STATE_FORCE &&
      (shape.action_dim != 1 || shape.configuration_dim != 1)) {
    return InvalidArgumentError(
        "model: the force input needs one action and one configuration "
        "dimension");
  }
  if (shape.input != model::MODEL_INPUT_STATE_FORCE &&
      shape.input != model::MODEL_INPUT_STATE_ACTION_CONFIGURATION) {
    return InvalidArgumentError("model: input kind is not set");
  }
  if (!(shape.min_log_variance < shape.max_log_variance) ||
      !std::isfinite(shape.min_log_variance) ||
      !std::isfinite(shape.max_log_variance)) {
    return InvalidArgumentError(
        "model: min_log_variance must be below max_log_variance");
  }
  const int input_dim = shape.state_dim + FeatureCount(shape);
  REMPS_ASSIGN_OR_RETURN(Mlp mean,
                         Mlp::Create(input_dim, shape.hidden, shape.state_dim));
  REMPS_ASSIGN_OR_RETURN(Mlp log_variance,
                         Mlp::Create(input_dim, shape.hidden, shape.state_dim));
  return GaussianMlpModel(shape, std::move(mean), std::move(log_variance));
}

Status GaussianMlpModel::SetStandardisation(std::vector<double> input_mean,
                                            std::vector<double> input_std,
                                            std::vector<double> delta_mean,
                                            std::vector<double> delta_std) {
  const size_t in = static_cast<size_t>(input_dim());
  const size_t sd = static_cast<size_t>(state_dim());
  if (input_mean.size() != in || input_std.size() != in ||
      delta_mean.size() != sd || delta_std.size() != sd) {
    return InvalidArgumentError("model: standardisation sizes do not match");
  }
  const auto positive = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(),
                       [](double x) { return std::isfinite(x) && x > 0; });
  };
  if (!AllFinite(input_mean) || !AllFinite(delta_mean) ||
      !positive(input_std) || !positive(delta_std)) {
    return InvalidArgumentError(
        "model: standardisation means must be finite and stds positive");
  }
  input_mean_ = std::move(input_mean);
  input_std_ = std::move(input_std);
  delta_mean_ = std::move(delta_mean);
  delta_std_ = std::move(delta_std);
  log_std_sum_ = 0;
  for (double s : delta_std_) log_std_sum_ += std::log(s);
  return OkStatus();
}

std::vector<double> GaussianMlpModel::network_params() const {
  std::vector<double> params(mean_.params().begin(), mean_.params().end());
  params.insert(params.end(), log_variance_.params().begin(),
                log_variance_.params().end());
  return params;
}

void GaussianMlpModel::SetNetworkParams(std::span<const double> params) {
  const size_t m = static_cast<size_t>(mean_.num_params());
  mean_.SetParams(params.first(m));
  log_variance_.SetParams(params.subspan(m));
}

void GaussianMlpModel::InitRandom(Rng& rng) {
  mean_.InitRandom(rng, 1.0);
  // A small log-variance network: the fit starts from unit spread everywhere.
  log_variance_.InitRandom(rng, 0.1);
}

double GaussianMlpModel::ClipLogVariance(double raw, double* derivative) const {
  const double hi = shape_.max_log_variance, lo = shape_.min_log_variance;
  double d_upper = 0, d_value = 0;
  // Both derivatives are σ of the softplus arguments: d/draw softplus(hi −
  // raw) = −σ(hi − raw), and the outer softplus's is σ(upper − lo).
  const double upper = hi - Softplus(hi - raw, &d_upper);
  const double value = lo + Softplus(upper - lo, &d_value);
  if (derivative) *derivative = d_upper * d_value;
  return value;
}

// ------------------------------------------------------------ storage

model::GaussianMlpModelProto GaussianMlpModel::ToProto() const {
  model::GaussianMlpModelProto proto;
  proto.set_format_version(kFormatVersion);
  proto.set_state_dim(shape_.state_dim);
  proto.set_action_dim(shape_.action_dim);
  proto.set_configuration_dim(shape_.configuration_dim);
  proto.set_input(shape_.input);
  proto.mutable_input_mean()->Add(input_mean_.begin(), input_mean_.end());
  proto.mutable_input_std()->Add(input_std_.begin(), input_std_.end());
  proto.mutable_delta_mean()->Add(delta_mean_.begin(), delta_mean_.end());
  proto.mutable_delta_std()->Add(delta_std_.begin(), delta_std_.end());
  MlpToProto(mean_, shape_.hidden, *proto.mutable_mean());
  MlpToProto(log_variance_, shape_.hidden, *proto.mutable_log_variance());
  proto.set_min_log_variance(shape_.min_log_variance);
  proto.set_max_log_variance(shape_.max_log_variance);
  proto.set_train_log_likelihood(fit_record_.train_log_likelihood);
  proto.set_held_out_log_likelihood(fit_record_.held_out_log_likelihood);
  proto.set_train_transitions(fit_record_.train_transitions);
  proto.set_held_out_transitions(fit_record_.held_out_transitions);
  return proto;
}

Result<GaussianMlpModel> GaussianMlpModel::FromProto(
    const model::GaussianMlpModelProto& proto) {
  if (proto.format_version() != kFormatVersion) {
    return InvalidArgumentError(
        "model: format version " + std::to_string(proto.format_version()) +
        " (this build reads " + std::to_string(kFormatVersion) + ")");
  }
  GaussianMlpModelShape shape{
      .state_dim = static_cast<int>(proto.state_dim()),
      .action_dim = static_cast<int>(proto.action_dim()),
      .configuration_dim = static_cast<int>(proto.configuration_dim()),
      .input = proto.input(),
      .hidden = {},
      .min_log_variance = proto.min_log_variance(),
      .max_log_variance = proto.max_log_variance()};
  if (proto.mean().widths_size() >= 2) {
    shape.hidden.assign(proto.mean().widths().begin() + 1,
                        proto.mean().widths().end() - 1);
  }
  REMPS_ASSIGN_OR_RETURN(GaussianMlpModel model, Create(shape));
  REMPS_ASSIGN_OR_RETURN(model.mean_,
                         MlpFromProto(proto.mean(), model.input_dim(),
                                      shape.state_dim, "model.mean"));
  REMPS_ASSIGN_OR_RETURN(model.log_variance_,
                         MlpFromProto(proto.log_variance(), model.input_dim(),
                                      shape.state_dim, "model.log_variance"));
  REMPS_RETURN_IF_ERROR(model.SetStandardisation(
      {proto.input_mean().begin(), proto.input_mean().end()},
      {proto.input_std().begin(), proto.input_std().end()},
      {proto.delta_mean().begin(), proto.delta_mean().end()},
      {proto.delta_std().begin(), proto.delta_std().end()}));
  model.fit_record_ = {
      .train_log_likelihood = proto.train_log_likelihood(),
      .held_out_log_likelihood = proto.held_out_log_likelihood(),
      .train_transitions = proto.train_transitions(),
      .held_out_transitions = proto.held_out_transitions()};
  return model;
}

Result<GaussianMlpModel> GaussianMlpModel::Load(
    const std::filesystem::path& path) {
  auto bytes = ReadChecksummedFile(path, kModelMagic, "model");
  if (!bytes) {
    // A missing model file is an I/O failure of the run that names it.
    if (bytes.error().code() == ErrorCode::kNotFound)
      return IoError(path.string() + ": cannot open the model");
    return std::unexpected(bytes.error());
  }
  model::GaussianMlpModelProto proto;
  if (!proto.ParseFromString(*bytes)) {
    return InvalidArgumentError(path.string() + ": not a fitted model");
  }
  Result<GaussianMlpModel> model = FromProto(proto);
  if (!model) return std::unexpected(model.error().WithContext(path.string()));
  return model;
}

Status GaussianMlpModel::Save(const std::filesystem::path& path) const {
  std::string bytes;
  if (!ToProto().SerializeToString(&bytes)) {
    return MakeError(ErrorCode::kInternal, "model: serialisation failed");
  }
  return WriteChecksummedFile(path, kModelMagic, bytes);
}

// ------------------------------------------------------------ evaluation

void GaussianMlpModel::Features(std::span<const double> s,
                                std::span<const double> a,
                                std::span<const double> omega,
                                std::span<double> x) const {
  std::copy(s.begin(), s.end(), x.begin());
  ActionConfigurationFeatures(a, omega, x.subspan(s.size()));
}

void GaussianMlpModel::ActionConfigurationFeatures(
    std::span<const double> a, std::span<const double> omega,
    std::span<double> features) const {
  if (shape_.input == model::MODEL_INPUT_STATE_FORCE) {
    features[0] = (a[0] > 0.5 ? 1.0 : -1.0) * omega[0];
  } else {
    std::copy(a.begin(), a.end(), features.begin());
    std::copy(omega.begin(), omega.end(), features.begin() + a.size());
  }
}

// Shared by the direct and the prepared evaluations: the state part of both
// networks' first layer (base_*) and the standardised target are given; the
// (a, ω) features are added here.
class PreparedGaussianMlp final : public PreparedTransitions {
 public:
  PreparedGaussianMlp(const GaussianMlpModel& model,
                      std::span<const double> states,
                      std::span<const double> next_states, size_t n)
      : model_(model) {
    const int sd = model.state_dim();
    const int h = model.mean_.first_width();
    base_mean_.resize(n * h);
    base_log_variance_.resize(n * h);
    target_.resize(n * sd);
    for (size_t i = 0; i < n; ++i) {
      model.StatePart(
          states.subspan(i * sd, sd), next_states.subspan(i * sd, sd),
          {base_mean_.data() + i * h, static_cast<size_t>(h)},
          {base_log_variance_.data() + i * h, static_cast<size_t>(h)},
          {target_.data() + i * sd, static_cast<size_t>(sd)});
    }
  }

  double LogDensityGradient(size_t i, std::span<const double> a,
                            std::span<const double> omega,
                            std::span<double> grad_omega) const override {
    const size_t h = static_cast<size_t>(model_.mean_.first_width());
    const size_t sd = static_cast<size_t>(model_.state_dim());
    return model_.FromStatePart(
        {base_mean_.data() + i * h, h}, {base_log_variance_.data() + i * h, h},
        {target_.data() + i * sd, sd}, a, omega, grad_omega);
  }

  // FromStatePart() for a block, with a matrix column per sample: the
  // networks by matrix products, the clip and the density on whole arrays.
  void LogDensityGradientBlock(size_t first, const SampleColumns& actions,
                               std::span<const double> omega,
                               std::span<double> log_density,
                               std::span<double> grad_omega) const override;

 private:
  const GaussianMlpModel& model_;
  AlignedVector base_mean_, base_log_variance_, target_;
};

void PreparedGaussianMlp::LogDensityGradientBlock(
    size_t first, const SampleColumns& actions, std::span<const double> omega,
    std::span<double> log_density, std::span<double> grad_omega) const {
  using RowMajorMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Strided = Eigen::Map<const RowMajorMatrix, 0, Eigen::OuterStride<>>;
  const GaussianMlpModel& m = model_;
  const Eigen::Index n = static_cast<Eigen::Index>(log_density.size());
  if (n == 0) return;
  const int sd = m.state_dim(), in = m.input_dim(), h = m.mean_.first_width();
  const int nf = in - sd;
  const bool force_input = m.shape_.input == model::MODEL_INPUT_STATE_FORCE;
  BlockScratch& b = ThreadBlockScratch();
  // The standardised (a, ω) features, one column per sample.
  b.features.resize(nf, n);
  if (force_input) {
    b.sign.resize(n);
    for (Eigen::Index j = 0; j < n; ++j)
      b.sign[j] = actions(static_cast<size_t>(j), 0) > 0.5 ? 1.0 : -1.0;
    b.features.row(0) =
        ((b.sign * omega[0] - m.input_mean_[sd]) / m.input_std_[sd])
            .matrix()
            .transpose();
  } else {
    const int ad = m.action_dim();
    for (int k = 0; k < ad; ++k) {
      b.features.row(k) =
          ((Eigen::Map<const Eigen::ArrayXd>(actions.column(k), n) -
            m.input_mean_[sd + k]) /
           m.input_std_[sd + k])
              .matrix()
              .transpose();
    }
    for (size_t k = 0; k < omega.size(); ++k) {
      const int f = ad + static_cast<int>(k);
      b.features.row(f).setConstant((omega[k] - m.input_mean_[sd + f]) /
                                    m.input_std_[sd + f]);
    }
  }
  // First layers: the prepared state part plus the features' columns of W₀.
  const Strided wm(m.mean_.weights(0).data() + sd, h, nf,
                   Eigen::OuterStride<>(in));
  const Strided wr(m.log_variance_.weights(0).data() + sd, h, nf,
                   Eigen::OuterStride<>(in));
  b.z_mean.noalias() = wm * b.features;
  b.z_mean +=
      Eigen::Map<const Eigen::MatrixXd>(base_mean_.data() + first * h, h, n);
  b.z_log_variance.noalias() = wr * b.features;
  b.z_log_variance += Eigen::Map<const Eigen::MatrixXd>(
      base_log_variance_.data() + first * h, h, n);
  m.mean_.ForwardBatchFromFirstPreActivation(b.z_mean, b.y_mean, b.mean_ws);
  m.log_variance_.ForwardBatchFromFirstPreActivation(
      b.z_log_variance, b.y_log_variance, b.log_variance_ws);
  // ClipLogVariance, entry by entry as arrays: l = lo + softplus(upper − lo)
  // with upper = hi − softplus(hi − raw); dl/draw = σ(hi − raw) σ(upper − lo).
  const double hi = m.shape_.max_log_variance, lo = m.shape_.min_log_variance;
  Eigen::ArrayXXd inner, d_inner, outer, d_outer;
  SoftplusBlock(hi - b.y_log_variance.array(), inner, d_inner);
  SoftplusBlock(hi - inner - lo, outer, d_outer);
  const Eigen::ArrayXXd l = lo + outer;
  const Eigen::ArrayXXd precision = (-l).exp();
  const Eigen::ArrayXXd e =
      Eigen::Map<const Eigen::MatrixXd>(target_.data() + first * sd, sd, n)
          .array() -
      b.y_mean.array();
  const Eigen::ArrayXXd e2p = e * e * precision;
  Eigen::Map<Eigen::ArrayXd>(log_density.data(), n) =
      -m.log_std_sum_ - 0.5 * ((kLog2Pi + l + e2p).colwise().sum()).transpose();
  b.dy_mean = (e * precision).matrix();
  b.dy_log_variance = ((-0.5 + 0.5 * e2p) * d_inner * d_outer).matrix();
  m.mean_.FirstPreActivationGradientBatch(b.dy_mean, b.mean_ws, b.dz_mean);
  m.log_variance_.FirstPreActivationGradientBatch(
      b.dy_log_variance, b.log_variance_ws, b.dz_log_variance);
  // ∂ log P / ∂(raw feature k), then through the features' dependence on ω.
  b.feature_gradient.noalias() = wm.transpose() * b.dz_mean;
  b.feature_gradient.noalias() += wr.transpose() * b.dz_log_variance;
  if (force_input) {
    Eigen::Map<Eigen::ArrayXd>(grad_omega.data(), n) =
        b.feature_gradient.row(0).transpose().array() * b.sign /
        m.input_std_[sd];
    return;
  }
  const int ad = m.action_dim();
  for (size_t k = 0; k < omega.size(); ++k) {
    const int f = ad + static_cast<int>(k);
    Eigen::Map<Eigen::ArrayXd>(grad_omega.data() + k * n, n) =
        b.feature_gradient.row(f).transpose().array() / m.input_std_[sd + f];
  }
}

void GaussianMlpModel::StatePart(std::span<const double> s,
                                 std::span<const double> s_next,
                                 std::span<double> base_mean,
                                 std::span<double> base_log_variance,
                                 std::span<double> target) const {
  const int sd = state_dim(), in = input_dim(), h = mean_.first_width();
  const auto wm = mean_.weights(0), wr = log_variance_.weights(0);
  const auto bm = mean_.bias(0), br = log_variance_.bias(0);
  Scratch& scratch = ThreadScratch();
  scratch.x.resize(sd);
  for (int c = 0; c < sd; ++c)
    scratch.x[c] = (s[c] - input_mean_[c]) / input_std_[c];
  for (int r = 0; r < h; ++r) {
    double m = bm[r], v = br[r];
    for (int c = 0; c < sd; ++c) {
      m += wm[r * in + c] * scratch.x[c];
      v += wr[r * in + c] * scratch.x[c];
    }
    base_mean[r] = m;
    base_log_variance[r] = v;
  }
  for (int d = 0; d < sd; ++d)
    target[d] = (s_next[d] - s[d] - delta_mean_[d]) / delta_std_[d];
}

double GaussianMlpModel::FromStatePart(
    std::span<const double> base_mean,
    std::span<const double> base_log_variance, std::span<const double> target,
    std::span<const double> a, std::span<const double> omega,
    std::span<double> grad_omega) const {
  const int sd = state_dim(), in = input_dim(), h = mean_.first_width();
  const int nf = in - sd;
  const auto wm = mean_.weights(0), wr = log_variance_.weights(0);
  Scratch& sc = ThreadScratch();
  sc.features.resize(nf);
  ActionConfigurationFeatures(a, omega, sc.features);
  for (int k = 0; k < nf; ++k)
    sc.features[k] =
        (sc.features[k] - input_mean_[sd + k]) / input_std_[sd + k];
  sc.z_mean.resize(h);
  sc.z_log_variance.resize(h);
  for (int r = 0; r < h; ++r) {
    double m = base_mean[r], v = base_log_variance[r];
    for (int k = 0; k < nf; ++k) {
      m += wm[r * in + sd + k] * sc.features[k];
      v += wr[r * in + sd + k] * sc.features[k];
    }
    sc.z_mean[r] = m;
    sc.z_log_variance[r] = v;
  }
  sc.y_mean.resize(sd);
  sc.y_log_variance.resize(sd);
  mean_.ForwardFromFirstPreActivation(sc.z_mean, sc.y_mean, sc.mean_ws);
  log_variance_.ForwardFromFirstPreActivation(
      sc.z_log_variance, sc.y_log_variance, sc.log_variance_ws);
  const bool gradient = !grad_omega.empty();
  sc.dy_mean.resize(sd);
  sc.dy_log_variance.resize(sd);
  double log_density = -log_std_sum_;
  for (int d = 0; d < sd; ++d) {
    double clip_derivative = 0;
    const double l = ClipLogVariance(sc.y_log_variance[d], &clip_derivative);
    const double precision = std::exp(-l);
    const double e = target[d] - sc.y_mean[d];
    log_density -= 0.5 * (kLog2Pi + l + e * e * precision);
    sc.dy_mean[d] = e * precision;
    sc.dy_log_variance[d] = (-0.5 + 0.5 * e * e * precision) * clip_derivative;
  }
  if (!gradient) return log_density;
  sc.dz_mean.resize(h);
  sc.dz_log_variance.resize(h);
  mean_.FirstPreActivationGradient(sc.dy_mean, sc.mean_ws, sc.dz_mean);
  log_variance_.FirstPreActivationGradient(
      sc.dy_log_variance, sc.log_variance_ws, sc.dz_log_variance);
  // ∂ log P / ∂(raw feature k), then through the features' dependence on ω.
  const auto feature_gradient = [&](int k) {
    double g = 0;
    for (int r = 0; r < h; ++r) {
      g += wm[r * in + sd + k] * sc.dz_mean[r] +
           wr[r * in + sd + k] * sc.dz_log_variance[r];
    }
    return g / input_std_[sd + k];
  };
  if (shape_.input == model::MODEL_INPUT_STATE_FORCE) {
    grad_omega[0] = feature_gradient(0) * (a[0] > 0.5 ? 1.0 : -1.0);
  } else {
    for (int j = 0; j < configuration_dim(); ++j)
      grad_omega[j] = feature_gradient(action_dim() + j);
  }
  return log_density;
}

double GaussianMlpModel::LogDensity(std::span<const double> s,
                                    std::span<const double> a,
                                    std::span<const double> s_next,
                                    std::span<const double> omega) const {
  return LogDensityGradient(s, a, s_next, omega, {});
}

double GaussianMlpModel::LogDensityGradient(
    std::span<const double> s, std::span<const double> a,
    std::span<const double> s_next, std::span<const double> omega,
    std::span<double> grad_omega) const {
  Scratch& sc = ThreadScratch();
  const size_t h = static_cast<size_t>(mean_.first_width());
  sc.base_mean.resize(h);
  sc.base_log_variance.resize(h);
  sc.target.resize(state_dim());
  StatePart(s, s_next, sc.base_mean, sc.base_log_variance, sc.target);
  // FromStatePart uses other scratch vectors only.
  return FromStatePart(sc.base_mean, sc.base_log_variance, sc.target, a, omega,
                       grad_omega);
}

std::unique_ptr<PreparedTransitions> GaussianMlpModel::Prepare(
    std::span<const double> states, std::span<const double> next_states,
    size_t n) const {
  return std::make_unique<PreparedGaussianMlp>(*this, states, next_states, n);
}

void GaussianMlpModel::Predict(std::span<const double> s,
                               std::span<const double> a,
                               std::span<const double> omega,
                               std::span<double> mean,
                               std::span<double> std) const {
  Scratch& sc = ThreadScratch();
  const int in = input_dim(), sd = state_dim();
  sc.x.resize(in);
  Features(s, a, omega, sc.x);
  for (int k = 0; k < in; ++k)
    sc.x[k] = (sc.x[k] - input_mean_[k]) / input_std_[k];
  sc.y_mean.resize(sd);
  sc.y_log_variance.resize(sd);
  mean_.Forward(sc.x, sc.y_mean, sc.mean_ws);
  log_variance_.Forward(sc.x, sc.y_log_variance, sc.log_variance_ws);
  for (int d = 0; d < sd; ++d) {
    mean[d] = s[d] + delta_mean_[d] + delta_std_[d] * sc.y_mean[d];
    std[d] = delta_std_[d] *
             std::exp(0.5 * ClipLogVariance(sc.y_log_variance[d], nullptr));
  }
}

}  // namespace remps
