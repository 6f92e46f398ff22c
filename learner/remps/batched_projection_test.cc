// The batched evaluation of the projections' objectives against the
// per-sample reference (ProjectionInput::evaluation), on the chain, the
// cart-pole with its exact and a learned model, and the racing task with a
// Gaussian MLP policy and a learned model: the loss and its gradient agree to
// rounding, and whole projections land on the same point.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "common/base/random.h"
#include "common/cmdp/cartpole.h"
#include "common/cmdp/chain.h"
#include "common/model/cartpole_model.h"
#include "common/model/chain_model.h"
#include "common/model/gaussian_mlp_model.h"
#include "common/policy/chain_policy.h"
#include "common/policy/gaussian_policy.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/racing/racing_cmdp.h"
#include "common/rollout/rollout.h"
#include "learner/remps/projection.h"

namespace remps {
namespace {

TransitionBatch Collect(const ConfMdp& env, const Policy& policy, size_t n,
                        uint64_t seed) {
  auto worker = *RolloutWorker::Create(env.Clone(), policy.Clone());
  TransitionBatch batch(env.spec().observation_space.dim(), policy.action_dim(),
                        n);
  EXPECT_TRUE(worker.FillBatch(seed, 0, batch).has_value());
  return batch;
}

// Weights as a REMPS dual gives them: uneven, with every seventh sample at
// zero (where a model's log-density may be −inf, which must not leak in).
std::vector<double> UnevenWeights(size_t n) {
  Rng rng(11);
  std::vector<double> weights(n);
  for (size_t i = 0; i < n; ++i)
    weights[i] = i % 7 == 3 ? 0.0 : std::exp(2 * rng.Normal());
  return weights;
}

struct Evaluated {
  double loss = 0;
  std::vector<double> grad;
};

Evaluated Evaluate(ProjectionInput input, Evaluation evaluation,
                   ProjectionTerm term, std::span<const double> z) {
  input.evaluation = evaluation;
  Evaluated out{0, std::vector<double>(z.size())};
  const Result<double> loss = ProjectionLoss(input, term, z, out.grad);
  EXPECT_TRUE(loss.has_value()) << loss.error().message();
  out.loss = loss.value_or(NAN);
  return out;
}

// Loss and every gradient component equal to rounding: relative 1e-10 of the
// loss, and 1e-9 of the gradient's largest component.
void ExpectBatchedEqualsPerSample(const ProjectionInput& input,
                                  ProjectionTerm term,
                                  std::span<const double> z) {
  const Evaluated reference = Evaluate(input, Evaluation::kPerSample, term, z);
  const Evaluated batched = Evaluate(input, Evaluation::kBatched, term, z);
  ASSERT_TRUE(std::isfinite(reference.loss));
  EXPECT_NEAR(batched.loss, reference.loss,
              1e-10 * std::max(1.0, std::abs(reference.loss)));
  double largest = 1e-300;
  for (double g : reference.grad) largest = std::max(largest, std::abs(g));
  for (size_t k = 0; k < z.size(); ++k) {
    ASSERT_TRUE(std::isfinite(reference.grad[k])) << k;
    EXPECT_NEAR(batched.grad[k], reference.grad[k], 1e-9 * largest)
        << "component " << k;
  }
}

std::vector<double> Concat(std::span<const double> a,
                           std::span<const double> b) {
  std::vector<double> out(a.begin(), a.end());
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

TEST(BatchedProjectionTest, ChainTermsEqualThePerSampleOnes) {
  auto env = *ChainCmdp::Create({});
  ASSERT_TRUE(env->Configure(std::vector<double>{0.8}).has_value());
  const auto policy = *ChainPolicy::Create(2, 0.3);
  const TransitionBatch batch = Collect(*env, *policy, 3'000, 1);
  const auto samples = *WeightedSamples::Create(batch, UnevenWeights(3'000));
  const ChainTransitionModel model(ChainParams{});
  const EnvSpec spec = env->spec();
  const ProjectionInput input{.samples = &samples,
                              .policy = policy.get(),
                              .model = &model,
                              .omega = {0.8},
                              .spec = &spec};
  const std::vector<double> theta{0.35}, omega{0.7};
  ExpectBatchedEqualsPerSample(input, ProjectionTerm::kPolicy, theta);
  ExpectBatchedEqualsPerSample(input, ProjectionTerm::kModel, omega);
  ExpectBatchedEqualsPerSample(input, ProjectionTerm::kStateKernel,
                               Concat(theta, omega));
}

struct CartPoleSamples {
  std::unique_ptr<CartPoleCmdp> env = *CartPoleCmdp::Create({});
  std::unique_ptr<LinearSoftmaxPolicy> policy =
      *LinearSoftmaxPolicy::Create(4, 2);
  TransitionBatch batch{4, 1, 0};
  WeightedSamples samples;

  CartPoleSamples() {
    EXPECT_TRUE(env->Configure(std::vector<double>{8.0}).has_value());
    EXPECT_TRUE(policy
                    ->SetParams(std::vector<double>{
                        0.2, -0.5, 1.0, 0.3, 0.1, -0.2, 0.5, -1.0, -0.3, -0.1})
                    .has_value());
    // Not a multiple of the block size, so the last block is partial.
    batch = Collect(*env, *policy, 5'000 + 37, 2);
    samples = *WeightedSamples::Create(batch, UnevenWeights(batch.size()));
  }
  ProjectionInput Input(const TransitionModel& model, const EnvSpec& spec,
                        int threads = 1) const {
    return {.samples = &samples,
            .policy = policy.get(),
            .model = &model,
            .omega = {8.0},
            .spec = &spec,
            .policy_l2 = 1e-3,
            .num_threads = threads};
  }
};

const std::vector<double> kOtherTheta = {0.1,  -0.4, 0.8,  0.6,  -0.1,
                                         -0.1, 0.2,  -0.7, -0.5, 0.2};

TEST(BatchedProjectionTest, CartPoleExactModelTermsEqualThePerSampleOnes) {
  CartPoleSamples f;
  const auto model = *CartPoleTransitionModel::Create({});
  const EnvSpec spec = f.env->spec();
  for (int threads : {1, 2}) {
    const ProjectionInput input = f.Input(model, spec, threads);
    ExpectBatchedEqualsPerSample(input, ProjectionTerm::kStateKernel,
                                 Concat(kOtherTheta, std::vector{6.5}));
    ExpectBatchedEqualsPerSample(input, ProjectionTerm::kPolicy, kOtherTheta);
    ExpectBatchedEqualsPerSample(input, ProjectionTerm::kModel,
                                 std::vector{9.25});
  }
}

GaussianMlpModel RandomModel(const GaussianMlpModelShape& shape,
                             uint64_t seed) {
  GaussianMlpModel model = *GaussianMlpModel::Create(shape);
  Rng rng(seed);
  model.InitRandom(rng);
  std::vector<double> params = model.network_params();
  for (double& p : params) p += 0.05 * rng.Normal();  // nonzero biases too
  model.SetNetworkParams(params);
  const int in = model.input_dim(), sd = shape.state_dim;
  std::vector<double> in_mean(in), in_std(in), delta_mean(sd), delta_std(sd);
  for (int k = 0; k < in; ++k) {
    in_mean[k] = 0.1 * rng.Normal();
    in_std[k] = 0.5 + rng.Uniform();
  }
  for (int k = 0; k < sd; ++k) {
    delta_mean[k] = 0.01 * rng.Normal();
    delta_std[k] = 0.05 + 0.1 * rng.Uniform();
  }
  EXPECT_TRUE(model.SetStandardisation(in_mean, in_std, delta_mean, delta_std)
                  .has_value());
  return model;
}

TEST(BatchedProjectionTest, CartPoleLearnedModelTermsEqualThePerSampleOnes) {
  CartPoleSamples f;
  const EnvSpec spec = f.env->spec();
  for (const auto input_kind :
       {model::MODEL_INPUT_STATE_FORCE,
        model::MODEL_INPUT_STATE_ACTION_CONFIGURATION}) {
    const GaussianMlpModel model = RandomModel({.state_dim = 4,
                                                .action_dim = 1,
                                                .configuration_dim = 1,
                                                .input = input_kind,
                                                .hidden = {16}},
                                               3);
    const ProjectionInput input = f.Input(model, spec);
    ExpectBatchedEqualsPerSample(input, ProjectionTerm::kStateKernel,
                                 Concat(kOtherTheta, std::vector{6.5}));
    ExpectBatchedEqualsPerSample(input, ProjectionTerm::kModel,
                                 std::vector{9.25});
  }
}

// The racing task on the shipped technical track at ω = 0.5, with
// racing_remps.txt's 32-unit policy at its start.
struct RacingTask {
  std::unique_ptr<RacingCmdp> env;
  std::vector<double> omega = std::vector<double>(kRacingSetupDim, 0.5);
  std::unique_ptr<GaussianPolicy> policy =
      *GaussianPolicy::Create(kRacingStateDim, kRacingActionDim,
                              {.hidden_widths = {32},
                               .initial_log_std = -0.5,
                               .initial_weight_scale = 1.0,
                               .init_seed = 1});
  RacingTask() {
    auto track = LoadTrack("technical");
    EXPECT_TRUE(track.has_value()) << track.error().message();
    env = *RacingCmdp::Create(std::make_shared<const Track>(std::move(*track)),
                              RacingParams{});
    EXPECT_TRUE(env->Configure(omega).has_value());
  }
};

TEST(BatchedProjectionTest, RacingTermsEqualThePerSampleOnes) {
  const RacingTask task;
  const ConfMdp& env = *task.env;
  const std::vector<double>& omega = task.omega;
  const auto& policy = task.policy;
  const TransitionBatch batch = Collect(env, *policy, 1'500 + 11, 3);
  const auto samples = *WeightedSamples::Create(batch, UnevenWeights(1'511));
  const GaussianMlpModel model =
      RandomModel({.state_dim = kRacingStateDim,
                   .action_dim = kRacingActionDim,
                   .configuration_dim = kRacingSetupDim,
                   .hidden = {32}},
                  5);
  const EnvSpec spec = env.spec();
  const ProjectionInput input{.samples = &samples,
                              .policy = policy.get(),
                              .model = &model,
                              .omega = omega,
                              .spec = &spec};
  std::vector<double> theta(policy->params().begin(), policy->params().end());
  Rng rng(9);
  for (double& t : theta) t += 0.05 * rng.Normal();
  ExpectBatchedEqualsPerSample(input, ProjectionTerm::kPolicy, theta);
  std::vector<double> other_omega(kRacingSetupDim);
  for (double& w : other_omega) w = rng.Uniform();
  ExpectBatchedEqualsPerSample(input, ProjectionTerm::kModel, other_omega);
}

// Eigen splits a vectorised reduction between vector and scalar code by where
// its data starts, so buffers whose alignment followed the heap would round
// differently from one run to the next. Evaluating again with the heap in
// other states must give the same bits: a resumed or distributed run repeats
// an in-process one exactly.
TEST(BatchedProjectionTest, ARacingPolicyGradientRepeatsBitForBit) {
  const RacingTask task;
  const ConfMdp& env = *task.env;
  const std::vector<double>& omega = task.omega;
  const auto& policy = task.policy;
  const TransitionBatch batch = Collect(env, *policy, 3'000, 3);
  const auto samples = *WeightedSamples::Create(batch, UnevenWeights(3'000));
  const EnvSpec spec = env.spec();
  const ProjectionInput input{.samples = &samples,
                              .policy = policy.get(),
                              .omega = omega,
                              .spec = &spec};
  const std::vector<double> theta(policy->params().begin(),
                                  policy->params().end());
  std::vector<Evaluated> results;
  std::vector<std::unique_ptr<char[]>> shifts;
  for (int repeat = 0; repeat < 8; ++repeat) {
    shifts.emplace_back(new char[8 + 8 * repeat]);  // moves later buffers
    results.push_back(
        Evaluate(input, Evaluation::kBatched, ProjectionTerm::kPolicy, theta));
  }
  for (size_t k = 1; k < results.size(); ++k) {
    EXPECT_EQ(results[k].loss, results[0].loss) << "repeat " << k;
    EXPECT_EQ(results[k].grad, results[0].grad) << "repeat " << k;
  }
}

TEST(BatchedProjectionTest, CartPoleKernelGradientsRepeatBitForBit) {
  CartPoleSamples f;
  const auto exact = *CartPoleTransitionModel::Create({});
  const GaussianMlpModel learned =
      RandomModel({.state_dim = 4,
                   .action_dim = 1,
                   .configuration_dim = 1,
                   .input = model::MODEL_INPUT_STATE_FORCE,
                   .hidden = {16}},
                  3);
  const EnvSpec spec = f.env->spec();
  const std::vector<double> z = Concat(kOtherTheta, std::vector{6.5});
  for (const TransitionModel* model :
       {static_cast<const TransitionModel*>(&exact),
        static_cast<const TransitionModel*>(&learned)}) {
    std::vector<Evaluated> results;
    std::vector<std::unique_ptr<char[]>> shifts;
    for (int repeat = 0; repeat < 8; ++repeat) {
      shifts.emplace_back(new char[8 + 8 * repeat]);
      results.push_back(Evaluate(f.Input(*model, spec), Evaluation::kBatched,
                                 ProjectionTerm::kStateKernel, z));
    }
    for (size_t k = 1; k < results.size(); ++k) {
      EXPECT_EQ(results[k].loss, results[0].loss) << "repeat " << k;
      EXPECT_EQ(results[k].grad, results[0].grad) << "repeat " << k;
    }
  }
}

TEST(BatchedProjectionTest,
     AStateKernelProjectionLandsWhereThePerSampleOneDoes) {
  CartPoleSamples f;
  const auto model = *CartPoleTransitionModel::Create({});
  const EnvSpec spec = f.env->spec();
  ProjectionInput input = f.Input(model, spec);
  input.evaluation = Evaluation::kPerSample;
  const auto reference = ProjectStateKernel(input);
  ASSERT_TRUE(reference.has_value()) << reference.error().message();
  input.evaluation = Evaluation::kBatched;
  const auto batched = ProjectStateKernel(input);
  ASSERT_TRUE(batched.has_value()) << batched.error().message();
  EXPECT_NEAR(batched->omega[0], reference->omega[0], 1e-6);
  for (size_t k = 0; k < reference->theta.size(); ++k)
    EXPECT_NEAR(batched->theta[k], reference->theta[k], 1e-5) << k;
  EXPECT_NEAR(batched->final_objective, reference->final_objective, 1e-9);
}

TEST(BatchedProjectionTest, ProjectionLossNamesAWrongSizedPoint) {
  CartPoleSamples f;
  const auto model = *CartPoleTransitionModel::Create({});
  const EnvSpec spec = f.env->spec();
  std::vector<double> grad(3);
  const auto loss =
      ProjectionLoss(f.Input(model, spec), ProjectionTerm::kStateKernel,
                     std::vector<double>(3, 0.0), grad);
  ASSERT_FALSE(loss.has_value());
  EXPECT_NE(loss.error().message().find("not 11"), std::string::npos)
      << loss.error().message();
}

}  // namespace
}  // namespace remps
