// An actor's rollout (RolloutWorker::FillBatch, linear softmax policy, 10 000
// transitions) on the cart-pole in C++ against the same cart-pole written in
// numpy (deploy/python/tests/cartpole_numpy.py) run by the embedded
// interpreter, and on the cheapest Python environment (null_env.py), which
// isolates what the host itself costs per step.

#include <benchmark/benchmark.h>

#include "common/base/check.h"
#include "common/policy/linear_softmax_policy.h"
#include "common/registry/registry.h"
#include "common/rollout/rollout.h"

namespace remps {
namespace {

constexpr size_t kBatch = 10'000;

config::EnvironmentConfig Python(const std::string& file,
                                 const std::string& cls) {
  config::EnvironmentConfig env;
  auto* r = env.mutable_registered();
  r->set_name("python");
  (*r->mutable_options())["module"] = std::string(REMPS_SOURCE_DIR) + file;
  (*r->mutable_options())["class"] = cls;
  return env;
}

void Rollout(benchmark::State& state, const config::EnvironmentConfig& env) {
  auto made = MakeEnvironment(env);
  REMPS_CHECK(made.has_value());
  auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  // Balancing somewhat: episodes of about 200 steps, as late in training.
  (void)policy->SetParams(
      std::vector<double>{0, 0, -10, -2, 0, 0, 0, 10, 2, 0});
  auto worker = *RolloutWorker::Create(std::move(*made), std::move(policy));
  TransitionBatch batch(4, 1, kBatch);
  uint64_t seed = 1;
  for (auto _ : state) {
    batch.Clear();
    REMPS_CHECK(worker.FillBatch(seed++, 0, batch).has_value());
    benchmark::DoNotOptimize(batch.reward(kBatch - 1));
  }
  state.counters["transitions/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kBatch),
                         benchmark::Counter::kIsRate);
}

void BM_ActorRolloutCppCartPole(benchmark::State& state) {
  config::EnvironmentConfig env;
  env.mutable_cartpole();
  Rollout(state, env);
}
BENCHMARK(BM_ActorRolloutCppCartPole)->Unit(benchmark::kMillisecond);

void BM_ActorRolloutPythonCartPole(benchmark::State& state) {
  Rollout(state, Python("/deploy/python/tests/cartpole_numpy.py", "CartPole"));
}
BENCHMARK(BM_ActorRolloutPythonCartPole)->Unit(benchmark::kMillisecond);

void BM_ActorRolloutPythonNull(benchmark::State& state) {
  Rollout(state, Python("/deploy/python/bench/null_env.py", "Null"));
}
BENCHMARK(BM_ActorRolloutPythonNull)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace remps
