// One REMPS iteration (dual + projection) at the thesis's settings, in-process:
//   chain:     10 000 transitions at (θ, ω) = (0.2, 0.8), ε = 0.01, stationary
//   projection; cart-pole: 100 000 transitions, uniform linear softmax, ω = 8,
//   ε = 1e-3, state-kernel
//              projection with the exact model, on 1 and 2 threads.
// Reported in docs/performance.md.

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

#include "common/base/check.h"
#include "common/cmdp/cartpole.h"
#include "common/cmdp/chain.h"
#include "common/model/cartpole_model.h"
#include "common/model/chain_model.h"
#include "common/policy/chain_policy.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/rollout/rollout.h"
#include "learner/remps/dual.h"
#include "learner/remps/iteration_benchmark.h"
#include "learner/remps/remps_algorithm.h"

namespace remps {
namespace {

void BM_ChainRempsIteration(benchmark::State& state) {
  auto env = *ChainCmdp::Create({});
  (void)env->Configure(std::vector<double>{0.8});
  auto worker =
      *RolloutWorker::Create(env->Clone(), *ChainPolicy::Create(2, 0.2));
  TransitionBatch batch(2, 1, 10'000);
  REMPS_CHECK(worker.FillBatch(1, 0, batch).has_value());
  RempsAlgorithm remps({.epsilon = 0.01, .projection = Projection::kStationary},
                       *ChainPolicy::Create(2, 0.2),
                       std::make_shared<ChainTransitionModel>(ChainParams{}),
                       env->spec());
  const std::vector<double> theta{0.2}, omega{0.8};
  for (auto _ : state) {
    auto result =
        remps.Step({.samples = &batch, .theta = theta, .omega = omega});
    if (!result) state.SkipWithError(result.error().message().c_str());
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_ChainRempsIteration)->Unit(benchmark::kMillisecond);

TransitionBatch CartPoleSamples() {
  auto env = *CartPoleCmdp::Create({});
  (void)env->Configure(std::vector<double>{8.0});
  auto worker =
      *RolloutWorker::Create(env->Clone(), *LinearSoftmaxPolicy::Create(4, 2));
  TransitionBatch batch(4, 1, 100'000);
  REMPS_CHECK(worker.FillBatch(1, 0, batch).has_value());
  return batch;
}

void BM_CartPoleRempsIteration(benchmark::State& state) {
  const TransitionBatch batch = CartPoleSamples();
  auto env = *CartPoleCmdp::Create({});
  auto model = std::make_shared<CartPoleTransitionModel>(
      *CartPoleTransitionModel::Create({}));
  RempsAlgorithm remps({.epsilon = 1e-3,
                        .projection = Projection::kStateKernel,
                        .num_threads = static_cast<int>(state.range(0))},
                       *LinearSoftmaxPolicy::Create(4, 2), model, env->spec());
  RunIterations(state, remps, batch, std::vector<double>(10, 0.0), {8.0});
}
BENCHMARK(BM_CartPoleRempsIteration)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_DualOnCartPoleRewards(benchmark::State& state) {
  const TransitionBatch batch = CartPoleSamples();
  std::vector<double> rewards(batch.size());
  for (size_t i = 0; i < batch.size(); ++i) rewards[i] = batch.reward(i);
  for (auto _ : state) {
    auto dual = SolveDual(rewards, {}, {.epsilon = 1e-3});
    benchmark::DoNotOptimize(dual);
  }
}
BENCHMARK(BM_DualOnCartPoleRewards)->Unit(benchmark::kMillisecond);

// As in a run: warm-started from the last iteration's solution.
void BM_DualWarmStarted(benchmark::State& state) {
  const TransitionBatch batch = CartPoleSamples();
  std::vector<double> rewards(batch.size());
  for (size_t i = 0; i < batch.size(); ++i) rewards[i] = batch.reward(i);
  const double x = SolveDual(rewards, {}, {.epsilon = 1e-3})->x;
  int evaluations = 0;
  for (auto _ : state) {
    auto dual = SolveDual(rewards, {}, {.epsilon = 1e-3, .initial_x = x});
    evaluations = dual->evaluations;
    benchmark::DoNotOptimize(dual);
  }
  state.counters["evaluations"] = evaluations;
}
BENCHMARK(BM_DualWarmStarted)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace remps
