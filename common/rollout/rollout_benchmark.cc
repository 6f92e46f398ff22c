// Single-thread simulation throughput, transitions recorded into a batch
// buffer: the actor's hot path. Reported in docs/performance.md.

#include <benchmark/benchmark.h>

#include <vector>

#include "common/base/check.h"
#include "common/cmdp/cartpole.h"
#include "common/cmdp/chain.h"
#include "common/policy/chain_policy.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/rollout/rollout.h"

namespace remps {
namespace {

constexpr size_t kBatch = 100'000;

void ReportRate(benchmark::State& state, size_t per_iteration) {
  state.counters["transitions/s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * per_iteration),
      benchmark::Counter::kIsRate);
}

void BM_ChainRollout(benchmark::State& state) {
  RolloutWorker worker = *RolloutWorker::Create(*ChainCmdp::Create({}),
                                                *ChainPolicy::Create(2, 0.2));
  TransitionBatch batch(2, 1, kBatch);
  uint64_t seed = 1;
  for (auto _ : state) {
    batch.Clear();
    REMPS_CHECK(worker.FillBatch(seed++, 0, batch).has_value());
    benchmark::DoNotOptimize(batch.reward(kBatch - 1));
  }
  ReportRate(state, kBatch);
}
BENCHMARK(BM_ChainRollout)->Unit(benchmark::kMillisecond);

// balancing: a policy that balances somewhat (episodes of ~200 steps, as late
// in training); otherwise the thesis's zero-initialised uniform policy (~23
// steps, so resets weigh more).
RolloutWorker CartPoleWorker(bool balancing) {
  auto env = *CartPoleCmdp::Create({});
  (void)env->Configure(std::vector<double>{8.0});
  auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  if (balancing) {
    (void)policy->SetParams(
        std::vector<double>{0, 0, -10, -2, 0, 0, 0, 10, 2, 0});
  }
  return *RolloutWorker::Create(std::move(env), std::move(policy));
}

void BM_CartPoleRollout(benchmark::State& state) {
  RolloutWorker worker = CartPoleWorker(state.range(0) == 1);
  TransitionBatch batch(4, 1, kBatch);
  uint64_t seed = 1;
  for (auto _ : state) {
    batch.Clear();
    REMPS_CHECK(worker.FillBatch(seed++, 0, batch).has_value());
    benchmark::DoNotOptimize(batch.reward(kBatch - 1));
  }
  ReportRate(state, kBatch);
}
BENCHMARK(BM_CartPoleRollout)
    ->ArgName("balancing")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

// The raw environment step, no policy and no recording: the ceiling for the
// above.
void BM_CartPoleRawStep(benchmark::State& state) {
  auto env = *CartPoleCmdp::Create({});
  (void)env->Configure(std::vector<double>{8.0});
  Rng rng(1);
  std::vector<double> obs(4), action{0.0};
  env->Reset(rng, obs);
  size_t steps = 0;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      action[0] = obs[2] + 0.2 * obs[3] > 0 ? 1.0 : 0.0;
      if (env->Step(action, rng, obs).kind != StepKind::kRunning)
        env->Reset(rng, obs);
    }
    steps += 1000;
    benchmark::DoNotOptimize(obs[0]);
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CartPoleRawStep);

void BM_ChainRawStep(benchmark::State& state) {
  auto env = *ChainCmdp::Create({});
  Rng rng(1);
  std::vector<double> obs(2), action{0.0};
  env->Reset(rng, obs);
  size_t steps = 0;
  for (auto _ : state) {
    for (int i = 0; i < 1000; ++i) {
      action[0] = rng.Uniform() < 0.2 ? 0.0 : 1.0;
      if (env->Step(action, rng, obs).kind != StepKind::kRunning)
        env->Reset(rng, obs);
    }
    steps += 1000;
    benchmark::DoNotOptimize(obs[0]);
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps),
                                                 benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ChainRawStep);

}  // namespace
}  // namespace remps
