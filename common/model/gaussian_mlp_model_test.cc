#include "common/model/gaussian_mlp_model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "common/base/status_matchers.h"
#include "common/model/model_fitting.h"

namespace remps {
namespace {

// s' = s + A s + B a + C ω + N(0, diag σ²): a system the affine model can
// represent exactly.
struct LinearGaussian {
  double a[2][2] = {{0.0, 0.1}, {-0.2, 0.05}};
  double b[2] = {0.3, -0.5};
  double c[2] = {0.2, 0.4};
  double sigma[2] = {0.05, 0.2};

  void Mean(const double* s, double act, double omega, double* out) const {
    for (int d = 0; d < 2; ++d) {
      out[d] =
          s[d] + a[d][0] * s[0] + a[d][1] * s[1] + b[d] * act + c[d] * omega;
    }
  }
  double LogDensity(const double* s, double act, double omega,
                    const double* next) const {
    double mean[2], ll = 0;
    Mean(s, act, omega, mean);
    for (int d = 0; d < 2; ++d) {
      const double e = (next[d] - mean[d]) / sigma[d];
      ll += -0.5 * std::log(2 * std::numbers::pi) - std::log(sigma[d]) -
            0.5 * e * e;
    }
    return ll;
  }
  ModelDataset Sample(size_t n, uint64_t seed) const {
    Rng rng(seed);
    ModelDataset data{.state_dim = 2, .action_dim = 1, .configuration_dim = 1};
    for (size_t i = 0; i < n; ++i) {
      const double s[2] = {rng.Normal(), rng.Normal()};
      const double act = 2 * rng.Uniform() - 1, omega = 2 * rng.Uniform();
      double next[2];
      Mean(s, act, omega, next);
      for (int d = 0; d < 2; ++d) next[d] += sigma[d] * rng.Normal();
      data.Append(s, std::vector<double>{act}, next,
                  std::vector<double>{omega});
    }
    return data;
  }
};

TEST(ModelFittingTest, RecoversAKnownLinearGaussianSystem) {
  const LinearGaussian truth;
  const ModelDataset data = truth.Sample(20000, 7);
  const auto fitted = FitGaussianMlpModel(
      data, {.hidden = {}, .epochs = 40, .learning_rate = 3e-3, .seed = 3});
  ASSERT_TRUE(fitted.has_value()) << fitted.error().message();
  const GaussianMlpModel& model = fitted->model;
  Rng rng(99);
  for (int k = 0; k < 20; ++k) {
    const double s[2] = {rng.Normal(), rng.Normal()};
    const double act = 2 * rng.Uniform() - 1, omega = 2 * rng.Uniform();
    double expected[2], mean[2], std[2];
    truth.Mean(s, act, omega, expected);
    model.Predict(s, std::vector<double>{act}, std::vector<double>{omega}, mean,
                  std);
    for (int d = 0; d < 2; ++d) {
      EXPECT_NEAR(mean[d], expected[d], 0.1 * truth.sigma[d]) << "dim " << d;
      EXPECT_NEAR(std[d], truth.sigma[d], 0.05 * truth.sigma[d]) << "dim " << d;
    }
  }
  // Held-out log-likelihood within a few hundredths of a nat of the truth's.
  const ModelDataset fresh = truth.Sample(5000, 8);
  double true_ll = 0;
  for (size_t i = 0; i < fresh.size(); ++i) {
    true_ll += truth.LogDensity(&fresh.states[2 * i], fresh.actions[i],
                                fresh.omegas[i], &fresh.next_states[2 * i]);
  }
  true_ll /= fresh.size();
  const auto model_ll = MeanLogLikelihood(model, fresh);
  ASSERT_TRUE(model_ll.has_value());
  EXPECT_NEAR(*model_ll, true_ll, 0.02);
  EXPECT_NEAR(fitted->stats.held_out_log_likelihood, true_ll, 0.05);
  EXPECT_EQ(fitted->stats.held_out_transitions, 2000u);
  // A good model has no ω-score bias on the system's data; one whose mean is
  // off has (here: the first state change predicted too large everywhere).
  const auto score = MeanOmegaScore(model, fresh);
  ASSERT_TRUE(score.has_value());
  EXPECT_NEAR((*score)[0], 0.0, 0.2);
  auto biased = model;
  auto params = biased.network_params();
  // The affine mean network: W (2 × 4), then the bias of each output.
  params[2 * 4 + 0] += 0.5;
  biased.SetNetworkParams(params);
  EXPECT_GT(std::abs((*MeanOmegaScore(biased, fresh))[0]), 1.0);
}

TEST(ModelFittingTest, ARefitFollowsAChangedSystemAndRemovesItsOmegaBias) {
  const LinearGaussian before;
  const auto fitted = FitGaussianMlpModel(
      before.Sample(20000, 7),
      {.hidden = {}, .epochs = 20, .learning_rate = 3e-3, .seed = 3});
  ASSERT_TRUE(fitted.has_value()) << fitted.error().message();
  LinearGaussian after;  // the configuration now acts more on s0, less on s1
  after.c[0] = 0.5;
  after.c[1] = 0.1;
  const ModelDataset train = after.Sample(20000, 11),
                     held_out = after.Sample(5000, 12);
  const auto stale = *SummariseOmegaScore(fitted->model, held_out);
  EXPECT_GT(std::abs(stale.mean[0]), 10 * stale.standard_error[0]);

  const auto refit =
      RefitGaussianMlpModel(fitted->model, train, held_out,
                            {.epochs = 30, .learning_rate = 1e-2, .seed = 5});
  ASSERT_TRUE(refit.has_value()) << refit.error().message();
  EXPECT_NEAR(refit->stats.start_held_out_log_likelihood,
              *MeanLogLikelihood(fitted->model, held_out), 1e-9);
  EXPECT_GT(refit->stats.held_out_log_likelihood,
            refit->stats.start_held_out_log_likelihood + 1.0);
  EXPECT_NEAR(refit->stats.held_out_log_likelihood,
              *MeanLogLikelihood(refit->model, held_out), 1e-9);
  EXPECT_GT(refit->stats.best_epoch, 0);
  // The warm start keeps the standardisation the model was fitted with.
  EXPECT_EQ(refit->model.input_mean(), fitted->model.input_mean());
  EXPECT_EQ(refit->model.delta_std(), fitted->model.delta_std());
  const auto fresh = *SummariseOmegaScore(refit->model, held_out);
  EXPECT_LT(std::abs(fresh.mean[0]), 4 * fresh.standard_error[0]);
  EXPECT_EQ(refit->model.fit_record().held_out_transitions, 5000u);
  EXPECT_EQ(refit->model.fit_record().train_transitions, 20000u);
}

TEST(ModelFittingTest, ARefitWithoutEpochsOnlyEvaluatesAndBadInputIsRefused) {
  const LinearGaussian truth;
  const auto fitted = FitGaussianMlpModel(
      truth.Sample(2000, 7), {.hidden = {}, .epochs = 2, .seed = 3});
  ASSERT_TRUE(fitted.has_value());
  const ModelDataset held_out = truth.Sample(500, 9);
  const auto evaluated = RefitGaussianMlpModel(fitted->model, ModelDataset{},
                                               held_out, {.epochs = 0});
  ASSERT_TRUE(evaluated.has_value()) << evaluated.error().message();
  EXPECT_EQ(evaluated->model.network_params(), fitted->model.network_params());
  EXPECT_EQ(evaluated->stats.best_epoch, 0);
  EXPECT_EQ(evaluated->stats.held_out_log_likelihood,
            evaluated->stats.start_held_out_log_likelihood);

  EXPECT_THAT(RefitGaussianMlpModel(fitted->model, held_out, ModelDataset{},
                                    {.epochs = 1}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(RefitGaussianMlpModel(fitted->model, ModelDataset{}, held_out,
                                    {.epochs = 1}),
              HasError(ErrorCode::kInvalidArgument));
  ModelDataset wider{.state_dim = 3, .action_dim = 1, .configuration_dim = 1};
  for (int i = 0; i < 30; ++i) {
    wider.Append(std::vector<double>{0, 0, 0}, std::vector<double>{0},
                 std::vector<double>{0, 0, 0}, std::vector<double>{1});
  }
  const auto mismatched =
      RefitGaussianMlpModel(fitted->model, wider, held_out, {.epochs = 1});
  ASSERT_FALSE(mismatched.has_value());
  EXPECT_NE(mismatched.error().message().find("training set's dims"),
            std::string::npos);
  EXPECT_THAT(RefitGaussianMlpModel(fitted->model, held_out, held_out,
                                    {.epochs = 1, .learning_rate = 0}),
              HasError(ErrorCode::kInvalidArgument));
}

GaussianMlpModel RandomModel(model::ModelInput input, int action_dim,
                             uint64_t seed) {
  auto model = *GaussianMlpModel::Create({.state_dim = 3,
                                          .action_dim = action_dim,
                                          .configuration_dim = 1,
                                          .input = input,
                                          .hidden = {8, 6}});
  Rng rng(seed);
  model.InitRandom(rng);
  std::vector<double> params = model.network_params();
  for (double& p : params) p += 0.2 * rng.Normal();
  model.SetNetworkParams(params);
  std::vector<double> in_mean(model.input_dim()), in_std(model.input_dim());
  for (int k = 0; k < model.input_dim(); ++k) {
    in_mean[k] = 0.3 * rng.Normal();
    in_std[k] = 0.5 + rng.Uniform();
  }
  EXPECT_TRUE(model
                  .SetStandardisation(in_mean, in_std, {0.1, -0.2, 0.0},
                                      {0.5, 1.5, 2.0})
                  .has_value());
  return model;
}

TEST(GaussianMlpModelTest, OmegaGradientMatchesFiniteDifferences) {
  for (const auto input : {model::MODEL_INPUT_STATE_FORCE,
                           model::MODEL_INPUT_STATE_ACTION_CONFIGURATION}) {
    const GaussianMlpModel model = RandomModel(input, 1, 5);
    const std::vector<double> s = {0.2, -0.4, 0.7}, next = {0.5, -0.1, 1.9};
    const std::vector<double> prepared_states = s, prepared_next = next;
    const auto prepared = model.Prepare(prepared_states, prepared_next, 1);
    for (const double action : {0.0, 1.0}) {
      const std::vector<double> a = {action};
      const double omega = 1.3, h = 1e-6;
      double grad = 0, prepared_grad = 0;
      const double ll = model.LogDensityGradient(
          s, a, next, std::vector<double>{omega}, {&grad, 1});
      const double fd =
          (model.LogDensity(s, a, next, std::vector<double>{omega + h}) -
           model.LogDensity(s, a, next, std::vector<double>{omega - h})) /
          (2 * h);
      EXPECT_NEAR(grad, fd, 1e-6 * (1 + std::abs(fd)))
          << "input " << input << ", action " << action;
      EXPECT_TRUE(std::isfinite(ll));
      EXPECT_NEAR(model.LogDensity(s, a, next, std::vector<double>{omega}), ll,
                  1e-12);
      const double prepared_ll = prepared->LogDensityGradient(
          0, a, std::vector<double>{omega}, {&prepared_grad, 1});
      EXPECT_NEAR(prepared_ll, ll, 1e-10);
      EXPECT_NEAR(prepared_grad, grad, 1e-10);
    }
  }
}

// A block of samples through LogDensityGradientBlock() against the
// per-sample default, for both inputs, two hidden layers, and two actions
// (one with an action outside {0, 1} for the force input).
TEST(GaussianMlpModelTest, BlockEvaluationEqualsThePerSampleOne) {
  for (const auto input : {model::MODEL_INPUT_STATE_FORCE,
                           model::MODEL_INPUT_STATE_ACTION_CONFIGURATION}) {
    const GaussianMlpModel model = RandomModel(input, 1, 8);
    Rng rng(12);
    const size_t n = 41, first = 3, total = n + 5;
    std::vector<double> states(3 * total), next(3 * total), actions(n);
    for (double& x : states) x = rng.Normal();
    for (double& x : next) x = rng.Normal();
    for (double& a : actions) a = std::floor(3 * rng.Uniform());
    const auto prepared = model.Prepare(states, next, total);
    const std::vector<double> omega{0.7};
    const SampleColumns columns{actions.data(), n, n, 1};
    std::vector<double> ll(n), grad(n), ll_reference(n), grad_reference(n);
    prepared->LogDensityGradientBlock(first, columns, omega, ll, grad);
    prepared->PreparedTransitions::LogDensityGradientBlock(
        first, columns, omega, ll_reference, grad_reference);
    for (size_t j = 0; j < n; ++j) {
      EXPECT_NEAR(ll[j], ll_reference[j],
                  1e-12 * std::max(1.0, std::abs(ll_reference[j])))
          << "input " << input << ", sample " << j;
      EXPECT_NEAR(grad[j], grad_reference[j],
                  1e-12 * std::max(1.0, std::abs(grad_reference[j])))
          << "input " << input << ", sample " << j;
    }
  }
}

TEST(ModelFittingTest, ObjectiveGradientMatchesFiniteDifferences) {
  GaussianMlpModel model =
      RandomModel(model::MODEL_INPUT_STATE_ACTION_CONFIGURATION, 1, 8);
  Rng rng(4);
  ModelDataset data{.state_dim = 3, .action_dim = 1, .configuration_dim = 1};
  for (int i = 0; i < 7; ++i) {
    const double s[3] = {rng.Normal(), rng.Normal(), rng.Normal()};
    const double next[3] = {rng.Normal(), rng.Normal(), rng.Normal()};
    data.Append(s, std::vector<double>{rng.Uniform()}, next,
                std::vector<double>{2 * rng.Uniform()});
  }
  const std::vector<size_t> rows = {0, 2, 3, 6, 2};
  std::vector<double> gradient;
  BatchLogLikelihood(model, data, rows, &gradient);
  const std::vector<double> params = model.network_params();
  ASSERT_EQ(gradient.size(), params.size());
  const double h = 1e-6;
  for (size_t k = 0; k < params.size(); k += 3) {
    auto plus = params, minus = params;
    plus[k] += h;
    minus[k] -= h;
    model.SetNetworkParams(plus);
    const double up = BatchLogLikelihood(model, data, rows, nullptr);
    model.SetNetworkParams(minus);
    const double down = BatchLogLikelihood(model, data, rows, nullptr);
    model.SetNetworkParams(params);
    EXPECT_NEAR(gradient[k], (up - down) / (2 * h), 1e-6) << "param " << k;
  }
}

TEST(ModelFittingTest, BadDataAndOptionsAreRejectedWithTheirReason) {
  const LinearGaussian truth;
  ModelDataset data = truth.Sample(100, 1);
  ModelDataset nan = data;
  nan.next_states[17] = std::nan("");
  const auto rejected = FitGaussianMlpModel(nan, {});
  ASSERT_FALSE(rejected.has_value());
  EXPECT_NE(rejected.error().message().find("transition 8 has a next state"),
            std::string::npos);
  ModelDataset ragged = data;
  ragged.omegas.pop_back();
  EXPECT_THAT(FitGaussianMlpModel(ragged, {}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(FitGaussianMlpModel(truth.Sample(10, 2), {}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(FitGaussianMlpModel(data, {.held_out_fraction = 1.0}),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(FitGaussianMlpModel(data, {.epochs = 0}),
              HasError(ErrorCode::kInvalidArgument));
  // The force input needs one action and one configuration dimension.
  EXPECT_THAT(
      GaussianMlpModel::Create({.state_dim = 2,
                                .action_dim = 2,
                                .configuration_dim = 1,
                                .input = model::MODEL_INPUT_STATE_FORCE}),
      HasError(ErrorCode::kInvalidArgument));
  // A model evaluated on data of other dims.
  const GaussianMlpModel model =
      RandomModel(model::MODEL_INPUT_STATE_FORCE, 1, 2);
  EXPECT_THAT(MeanLogLikelihood(model, data),
              HasError(ErrorCode::kInvalidArgument));
}

TEST(GaussianMlpModelTest, SavedModelsLoadIdenticallyAndCorruptOnesFail) {
  const GaussianMlpModel model =
      RandomModel(model::MODEL_INPUT_STATE_FORCE, 1, 6);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("remps_model_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(model.Save(dir / "model.pb").has_value());
  const auto loaded = GaussianMlpModel::Load(dir / "model.pb");
  ASSERT_TRUE(loaded.has_value()) << loaded.error().message();
  const std::vector<double> s = {0.1, 0.2, 0.3}, next = {0.0, 0.4, 0.1};
  for (const double action : {0.0, 1.0}) {
    EXPECT_EQ(loaded->LogDensity(s, std::vector<double>{action}, next,
                                 std::vector<double>{2.0}),
              model.LogDensity(s, std::vector<double>{action}, next,
                               std::vector<double>{2.0}));
  }
  auto proto = model.ToProto();
  proto.mutable_mean()->mutable_params()->RemoveLast();
  EXPECT_THAT(GaussianMlpModel::FromProto(proto),
              HasError(ErrorCode::kInvalidArgument));
  proto = model.ToProto();
  proto.set_delta_std(1, 0.0);
  EXPECT_THAT(GaussianMlpModel::FromProto(proto),
              HasError(ErrorCode::kInvalidArgument));
  std::ofstream(dir / "junk.pb") << "not a model";
  EXPECT_THAT(GaussianMlpModel::Load(dir / "junk.pb"),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(GaussianMlpModel::Load(dir / "missing.pb"),
              HasError(ErrorCode::kIo));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace remps

namespace remps {
namespace {

TEST(OmegaBiasWarningTest, NamesABiasedDimensionAndWhatToDo) {
  // The point mass of a new user's first fit: 14 standard errors from 0.
  const OmegaScoreSummary biased{.mean = {-0.0343, 0.001},
                                 .standard_error = {0.0024, 0.002}};
  const auto warning = OmegaBiasWarning(biased, {"friction", "mass"});
  ASSERT_TRUE(warning.has_value());
  EXPECT_NE(warning->find("friction: -0.0343 (s.e. 0.0024, 14 s.e. from 0)"),
            std::string::npos)
      << *warning;
  EXPECT_EQ(warning->find("mass"), std::string::npos) << *warning;
  EXPECT_NE(warning->find("configurator.max_change"), std::string::npos);
  // Within the bound, or with no spread to judge by: no warning.
  EXPECT_FALSE(OmegaBiasWarning({.mean = {0.016}, .standard_error = {0.008}},
                                {"friction"}));
  EXPECT_FALSE(OmegaBiasWarning({.mean = {0.0}, .standard_error = {0.0}}, {}));
  // Unnamed dimensions are numbered.
  const auto unnamed =
      OmegaBiasWarning({.mean = {1.0}, .standard_error = {0.1}}, {});
  ASSERT_TRUE(unnamed.has_value());
  EXPECT_NE(unnamed->find("omega_0: 1"), std::string::npos) << *unnamed;
}

}  // namespace
}  // namespace remps
