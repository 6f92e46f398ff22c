// The sampler seam: how the learner obtains the sample set of one iteration.
// The in-process sampler (in_process_sampler.h) runs the rollout on threads;
// the DDS runtime implements the same interface with actor processes.
//
// Contract, for reproducibility whatever the implementation: the sample set of
// iteration k under (θ, ω) is episodes 0, 1, 2, … seeded with
// EpisodeSeed(IterationSeed(run_seed, k), e), concatenated in index order and
// cut at `budget` transitions (the last transition marked kBudgetCut if its
// episode goes on).

#ifndef REMPS_LEARNER_RUNNER_SAMPLER_H_
#define REMPS_LEARNER_RUNNER_SAMPLER_H_

#include <cstdint>
#include <span>

#include "common/base/random.h"
#include "common/base/status.h"
#include "common/rollout/rollout.h"
#include "common/rollout/transition_batch.h"

namespace remps {

// Statistics of a collected sample set.
struct SampleStats {
  size_t transitions = 0;
  size_t episodes = 0;  // episodes with at least one transition in the set
  size_t finished_episodes = 0;  // episodes that ended (terminal or time limit)
  double return_mean = 0;        // over finished episodes (NaN if none)
  double length_mean = 0;        // over finished episodes
  double reward_mean = 0;        // over transitions
};

// Computes SampleStats from a batch assembled per the contract above.
SampleStats ComputeSampleStats(const TransitionBatch& batch);

class Sampler {
 public:
  virtual ~Sampler() = default;

  // Fills `out` (cleared first; its capacity is the budget) with iteration's
  // samples.
  virtual Result<SampleStats> Collect(std::span<const double> theta,
                                      std::span<const double> omega,
                                      uint64_t iteration,
                                      TransitionBatch& out) = 0;
};

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_SAMPLER_H_
