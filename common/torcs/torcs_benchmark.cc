// One lap of real TORCS (forza, berniw 4, the setup at the middle of every
// range) through EvaluateTorcsSetup: the private directories, TORCS's start,
// the race and the results, end to end. Target: at most 1 s of wall time.

#include <benchmark/benchmark.h>

#include <vector>

#include "common/base/check.h"
#include "common/torcs/torcs_evaluator.h"

namespace remps {
namespace {

void BM_TorcsLapEvaluation(benchmark::State& state) {
  const auto torcs = TorcsInstallation::Find();
  REMPS_CHECK(torcs.has_value());
  const std::vector<double> omega(kTorcsSetupDim, 0.5);
  for (auto _ : state) {
    const auto lap = EvaluateTorcsSetup(*torcs, {}, omega);
    REMPS_CHECK(lap.has_value());
    benchmark::DoNotOptimize(lap->result.time_s);
  }
}
BENCHMARK(BM_TorcsLapEvaluation)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace remps
