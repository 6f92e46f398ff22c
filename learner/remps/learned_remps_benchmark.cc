// One REMPS iteration (dual + projection) with a learned Gaussian MLP model, at
// the shipped configs' settings, on one thread:
//   cart-pole: 50 000 transitions, uniform linear softmax, ω = 8, ε = 1e-3,
//              state-kernel projection, a 16-unit model over (s, F = ±ω)
//              (cartpole_remps_learned.txt);
//   racing:    20 000 transitions on the technical track, a 32-unit Gaussian
//              policy, ω = 0.5, ε = 0.01, disjoint projection, a 32-unit model
//              over (s, a, ω) (racing_remps.txt).
// The models are fitted here, briefly, on uniform-ω data: the benchmark times
// the projection's arithmetic, which does not depend on how good a model is.
// Counters: the objective evaluations per projection. Reported in
// docs/performance.md.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "common/base/check.h"
#include "common/cmdp/cartpole.h"
#include "common/model/model_fitting.h"
#include "common/policy/gaussian_policy.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/racing/racing_cmdp.h"
#include "common/record/recorded_dataset.h"
#include "common/rollout/rollout.h"
#include "learner/remps/dual.h"
#include "learner/remps/iteration_benchmark.h"
#include "learner/remps/projection.h"
#include "learner/remps/remps_algorithm.h"

namespace remps {
namespace {

TransitionBatch Collect(const ConfMdp& env, const Policy& policy, int state_dim,
                        int action_dim, size_t n, uint64_t seed) {
  auto worker = *RolloutWorker::Create(env.Clone(), policy.Clone());
  TransitionBatch batch(state_dim, action_dim, n);
  REMPS_CHECK(worker.FillBatch(seed, 0, batch).has_value());
  return batch;
}

// Transitions under `num_omegas` configurations spread over [low, high]^d.
ModelDataset SpreadData(ConfMdp& env, const Policy& policy, int state_dim,
                        int action_dim, std::span<const double> low,
                        std::span<const double> high, int num_omegas,
                        size_t per_omega) {
  ModelDataset data{.state_dim = state_dim,
                    .action_dim = action_dim,
                    .configuration_dim = static_cast<int>(low.size())};
  Rng rng(7);
  for (int k = 0; k < num_omegas; ++k) {
    std::vector<double> omega(low.size());
    for (size_t j = 0; j < omega.size(); ++j)
      omega[j] = low[j] + (high[j] - low[j]) * rng.Uniform();
    REMPS_CHECK(env.Configure(omega).has_value());
    AppendBatch(Collect(env, policy, state_dim, action_dim, per_omega, k + 1),
                omega, data);
  }
  return data;
}

void BM_CartPoleLearnedRempsIteration(benchmark::State& state) {
  auto env = *CartPoleCmdp::Create({});
  const auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  const std::vector<double> low{0.5}, high{15};
  const auto fitted = FitGaussianMlpModel(
      SpreadData(*env, *policy, 4, 1, low, high, 10, 5'000),
      {.input = model::MODEL_INPUT_STATE_FORCE, .hidden = {16}, .epochs = 3});
  REMPS_CHECK(fitted.has_value());
  REMPS_CHECK(env->Configure(std::vector<double>{8.0}).has_value());
  const TransitionBatch batch = Collect(*env, *policy, 4, 1, 50'000, 1);
  RempsAlgorithm remps({.epsilon = 1e-3,
                        .dual_regularisation = 1e-4,
                        .projection = Projection::kStateKernel},
                       policy->Clone(),
                       std::make_shared<GaussianMlpModel>(fitted->model),
                       env->spec());
  RunIterations(state, remps, batch, std::vector<double>(10, 0.0), {8.0});
}
BENCHMARK(BM_CartPoleLearnedRempsIteration)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The racing task on the shipped technical track, and racing_remps.txt's
// 32-unit policy at its start.
std::unique_ptr<RacingCmdp> TechnicalTrack() {
  auto track = LoadTrack("technical");
  REMPS_CHECK(track.has_value());
  return *RacingCmdp::Create(std::make_shared<const Track>(std::move(*track)),
                             RacingParams{});
}

std::unique_ptr<GaussianPolicy> ShippedRacingPolicy() {
  return *GaussianPolicy::Create(kRacingStateDim, kRacingActionDim,
                                 {.hidden_widths = {32},
                                  .initial_log_std = -0.5,
                                  .initial_weight_scale = 1.0,
                                  .init_seed = 1});
}

void BM_RacingLearnedRempsIteration(benchmark::State& state) {
  auto env = TechnicalTrack();
  const auto policy = ShippedRacingPolicy();
  const std::vector<double> low(kRacingSetupDim, 0.0),
      high(kRacingSetupDim, 1.0), omega(kRacingSetupDim, 0.5);
  const auto fitted =
      FitGaussianMlpModel(SpreadData(*env, *policy, kRacingStateDim,
                                     kRacingActionDim, low, high, 10, 2'000),
                          {.hidden = {32}, .epochs = 3});
  REMPS_CHECK(fitted.has_value());
  REMPS_CHECK(env->Configure(omega).has_value());
  const TransitionBatch batch =
      Collect(*env, *policy, kRacingStateDim, kRacingActionDim, 20'000, 1);
  RempsAlgorithm remps(
      {.epsilon = 0.01, .projection = Projection::kDisjoint}, policy->Clone(),
      std::make_shared<GaussianMlpModel>(fitted->model), env->spec());
  const auto theta = policy->params();
  RunIterations(state, remps, batch, {theta.begin(), theta.end()}, omega);
}
BENCHMARK(BM_RacingLearnedRempsIteration)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The racing policy projection alone, stopped after at most N evaluations of
// L-BFGS: what the cap costs in the objective (the weighted mean
// log-likelihood it reaches) and how far θ stops from where 1000 evaluations
// take it.
void BM_RacingPolicyProjectionCap(benchmark::State& state) {
  auto env = TechnicalTrack();
  const auto policy = ShippedRacingPolicy();
  const std::vector<double> omega(kRacingSetupDim, 0.5);
  REMPS_CHECK(env->Configure(omega).has_value());
  const TransitionBatch batch =
      Collect(*env, *policy, kRacingStateDim, kRacingActionDim, 20'000, 1);
  std::vector<double> rewards(batch.size());
  for (size_t i = 0; i < batch.size(); ++i) rewards[i] = batch.reward(i);
  const auto dual = SolveDual(rewards, {}, {.epsilon = 0.01});
  REMPS_CHECK(dual.has_value());
  const auto samples = *WeightedSamples::Create(batch, dual->weights);
  const EnvSpec spec = env->spec();
  ProjectionInput input{.samples = &samples,
                        .policy = policy.get(),
                        .omega = omega,
                        .spec = &spec,
                        .max_evaluations = 1000};
  const auto reference = ProjectPolicyOnly(input);
  REMPS_CHECK(reference.has_value());
  input.max_evaluations = static_cast<int>(state.range(0));
  Result<ProjectionResult> result;
  for (auto _ : state) {
    result = ProjectPolicyOnly(input);
    REMPS_CHECK(result.has_value());
  }
  double distance = 0, size = 0;
  for (size_t k = 0; k < result->theta.size(); ++k) {
    distance += std::pow(result->theta[k] - reference->theta[k], 2);
    size += std::pow(reference->theta[k] - policy->params()[k], 2);
  }
  state.counters["evaluations"] = result->evaluations;
  state.counters["objective"] = result->final_objective;
  state.counters["objective_1000"] = reference->final_objective;
  state.counters["step_left"] = std::sqrt(distance / size);
}
BENCHMARK(BM_RacingPolicyProjectionCap)
    ->ArgName("max_evaluations")
    ->Arg(25)
    ->Arg(50)
    ->Arg(100)
    ->Arg(200)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace remps
