// One online refit of the cart-pole's learned model at the shipped settings
// (16 tanh units per network, input (s, F = ±ω), 3 epochs of minibatch Adam,
// batches of 256), on 200 000 training transitions with 50 000 held out, and
// the held-out ω-scores before and after it: the work of one refit's
// background thread. Reported in docs/performance.md.

#include <benchmark/benchmark.h>

#include <vector>

#include "common/base/check.h"
#include "common/cmdp/cartpole.h"
#include "common/model/model_fitting.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/record/recorded_dataset.h"
#include "common/rollout/rollout.h"

namespace remps {
namespace {

// Uniform-policy cart-pole transitions, 10 000 per ω on a grid over [0.5, 15].
ModelDataset CartPoleData(size_t n, uint64_t seed) {
  ModelDataset data{.state_dim = 4, .action_dim = 1, .configuration_dim = 1};
  auto env = *CartPoleCmdp::Create({});
  TransitionBatch batch(4, 1, 10'000);
  for (size_t part = 0; data.size() < n; ++part) {
    const std::vector<double> omega{0.5 + 14.5 * ((part * 7) % 20) / 19.0};
    (void)env->Configure(omega);
    auto worker = *RolloutWorker::Create(env->Clone(),
                                         *LinearSoftmaxPolicy::Create(4, 2));
    batch.Clear();
    REMPS_CHECK(worker.FillBatch(seed, part, batch).has_value());
    batch.Truncate(std::min(batch.size(), n - data.size()));
    AppendBatch(batch, omega, data);
  }
  return data;
}

void BM_CartPoleModelRefit(benchmark::State& state) {
  const ModelDataset train = CartPoleData(state.range(0), 1),
                     held_out = CartPoleData(50'000, 2);
  const auto start = FitGaussianMlpModel(
      CartPoleData(50'000, 3),
      {.input = model::MODEL_INPUT_STATE_FORCE, .hidden = {16}, .epochs = 5});
  REMPS_CHECK(start.has_value());
  for (auto _ : state) {
    auto before = SummariseOmegaScore(start->model, held_out);
    auto refit = RefitGaussianMlpModel(start->model, train, held_out,
                                       {.epochs = 3, .seed = 4});
    if (!refit) state.SkipWithError(refit.error().message().c_str());
    auto after = SummariseOmegaScore(refit->model, held_out);
    benchmark::DoNotOptimize(before);
    benchmark::DoNotOptimize(after);
  }
  state.counters["transitions"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_CartPoleModelRefit)
    ->Arg(200'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

}  // namespace
}  // namespace remps
