// Single-core throughput of the racing simulator (vehicle, track projection
// and the 19 range finders), driven by a keep-to-the-axis controller whose own
// cost is negligible; episodes restart when they end. Issue target: 500 000
// steps per second on one core. Reported in docs/performance.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "common/racing/racing_cmdp.h"

namespace remps {
namespace {

void BM_RacingStep(benchmark::State& state, const char* track_name) {
  auto env = *RacingCmdp::Create(
      std::make_shared<const Track>(*ShippedTrack(track_name)), {});
  Rng rng(1);
  std::vector<double> o(kRacingStateDim), action(2);
  env->Reset(rng, o);
  for (auto _ : state) {
    action[0] = std::clamp((90 - o[2]) / 20.0, -1.0, 1.0);
    action[1] = std::clamp(1.5 * o[0] - 0.5 * o[kTrackPosIndex], -1.0, 1.0);
    env->Step(action, rng, o);
    if (!env->episode_running()) env->Reset(rng, o);
    benchmark::DoNotOptimize(o.data());
  }
  state.counters["steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_RacingStep, technical, "technical");
BENCHMARK_CAPTURE(BM_RacingStep, fast, "fast");

// The vehicle alone, for the split between dynamics and sensors.
void BM_VehicleOnly(benchmark::State& state) {
  Vehicle car({}, {});
  car.Reset(0, 0, 0, 30);
  int k = 0;
  for (auto _ : state) {
    car.Advance((++k / 50) % 2 ? 0.6 : -0.3, 0.05, 0.02);
    if (car.speed() < 1) car.Reset(0, 0, 0, 30);
    benchmark::DoNotOptimize(car.state());
  }
  state.counters["steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_VehicleOnly);

}  // namespace
}  // namespace remps
