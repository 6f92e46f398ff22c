// Steps per second of the racing task through the SCR bridge (client and
// server in two threads of this process, loopback UDP, one round trip per
// step) against the same driver on the simulator in process. Reported in
// docs/performance.md.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include "common/base/check.h"
#include "common/racing/racing_cmdp.h"
#include "common/scr/scr_environment.h"
#include "common/scr/scr_server.h"

namespace remps {
namespace {

std::shared_ptr<const Track> TechnicalTrack() {
  return std::make_shared<const Track>(*ShippedTrack("technical"));
}

// Keep to the axis at 90 km/h; episodes restart when they end.
void Drive(benchmark::State& state, ConfMdp& env) {
  Rng rng(1);
  std::vector<double> o(kRacingStateDim), action(2);
  env.Reset(rng, o);
  for (auto _ : state) {
    action[0] = std::clamp((90 - o[2]) / 20.0, -1.0, 1.0);
    action[1] = std::clamp(1.5 * o[0] - 0.5 * o[kTrackPosIndex], -1.0, 1.0);
    env.Step(action, rng, o);
    if (!env.episode_running()) env.Reset(rng, o);
    benchmark::DoNotOptimize(o.data());
  }
  REMPS_CHECK(env.status().has_value());
  state.counters["steps/s"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_InProcess(benchmark::State& state) {
  auto env = *RacingCmdp::Create(TechnicalTrack(), {});
  Drive(state, *env);
}
BENCHMARK(BM_InProcess);

void BM_ScrBridge(benchmark::State& state) {
  ScrServer server = *ScrServer::Create({.port = 0, .track = TechnicalTrack()});
  std::atomic<bool> stop{false};
  std::thread serving([&] {
    REMPS_CHECK(server.Serve([&] { return stop.load(); }).has_value());
  });
  auto env = *ScrEnvironment::Create({.port = server.port()});
  Drive(state, *env);
  stop = true;
  serving.join();
}
BENCHMARK(BM_ScrBridge)->UseRealTime();

}  // namespace
}  // namespace remps
