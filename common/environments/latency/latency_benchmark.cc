// What waiting costs this machine, without remps: N threads that each step
// the latency environment (1 ms of waiting a step) under a fixed policy, and N
// threads that only sleep 1 ms. The second is the control of the scale
// figures (docs/performance.md, "Scale"): the rate it reaches at N threads is
// the most any runtime could collect from N waiting simulators here, since
// every wait is a timer and a context switch the kernel (and, in a VM, the
// hypervisor) pays for.

#include <benchmark/benchmark.h>

#include <chrono>
#include <thread>

#include "common/environments/latency/latency_cmdp.h"

namespace remps {
namespace {

void BM_ThreadsThatOnlySleep1ms(benchmark::State& state) {
  for (auto _ : state) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ThreadsThatOnlySleep1ms)
    ->ThreadRange(1, 512)
    ->UseRealTime()
    ->MinTime(2.0);

void BM_LatencyStepsOf1ms(benchmark::State& state) {
  auto env = *LatencyCmdp::Create({.step_wait_ms = 1.0});
  Rng rng(static_cast<uint64_t>(state.thread_index()) + 1);
  double x = 0;
  env->Reset(rng, {&x, 1});
  for (auto _ : state) {
    const double action = x < 0 ? 1 : 0;
    env->Step({&action, 1}, rng, {&x, 1});
    if (!env->episode_running()) env->Reset(rng, {&x, 1});
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LatencyStepsOf1ms)->ThreadRange(1, 512)->UseRealTime()->MinTime(2.0);

}  // namespace
}  // namespace remps
