// The timing loop the REMPS benchmarks share: one algorithm step per
// benchmark iteration on a fixed sample set, with the projection's evaluation
// count and the sample count as counters. For benchmark programs only.

#ifndef REMPS_LEARNER_REMPS_ITERATION_BENCHMARK_H_
#define REMPS_LEARNER_REMPS_ITERATION_BENCHMARK_H_

#include <benchmark/benchmark.h>

#include <vector>

#include "learner/remps/remps_algorithm.h"

namespace remps {

inline void RunIterations(benchmark::State& state, RempsAlgorithm& algorithm,
                          const TransitionBatch& batch,
                          const std::vector<double>& theta,
                          const std::vector<double>& omega) {
  double evaluations = 0;
  for (auto _ : state) {
    auto result =
        algorithm.Step({.samples = &batch, .theta = theta, .omega = omega});
    if (!result) {
      state.SkipWithError(result.error().message().c_str());
      return;
    }
    evaluations = result->projection_evaluations;
    benchmark::DoNotOptimize(result);
  }
  state.counters["evaluations"] = evaluations;
  state.counters["transitions"] = static_cast<double>(batch.size());
}

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_ITERATION_BENCHMARK_H_
