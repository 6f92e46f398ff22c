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

#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/base/random.h"
#include "common/base/status.h"
#include "common/rollout/rollout.h"
#include "common/rollout/transition_batch.h"

namespace remps {

// One actor as the learner last heard of it (from its status messages).
// How long a collection may go without a single step (in-process) or without
// a batch or a step of any actor (distributed) before the run stops.
inline constexpr std::chrono::milliseconds kDefaultProgressTimeout{60000};

struct ActorStats {
  uint32_t actor_id = 0;
  uint64_t transitions = 0, episodes = 0;  // produced over the run
  double transitions_per_second = 0;       // while simulating
  double idle_share = 0;                   // of its wall time
  uint64_t policy_version = 0, configuration_version = 0;
  double last_seen_s = 0;  // before the end of the collection
  bool live = false;       // heard of within the actor timeout
};

// What a distributed sampler measured of one collection.
struct TransportStats {
  // Proposing ω, waiting for the configurator to apply it, publishing θ.
  double publication_s = 0;
  // Accepted transitions per second of the collection after publication.
  double ingest_per_second = 0;
  uint32_t live_actors = 0;
  uint64_t late_batches = 0;      // over the run: work finished after its
                                  // iteration closed (expected, unused)
  uint64_t rejected_batches = 0;  // over the run: every other rejection
  std::vector<ActorStats> actors;
};

// Statistics of a collected sample set.
struct SampleStats {
  size_t transitions = 0;
  size_t episodes = 0;  // episodes with at least one transition in the set
  size_t finished_episodes = 0;  // episodes that ended (terminal or time limit)
  double return_mean = 0;        // over finished episodes (NaN if none)
  double length_mean = 0;        // over finished episodes
  double reward_mean = 0;        // over transitions
  // Set by samplers that have a transport (the DDS one).
  std::optional<TransportStats> transport;
  // The ω the samples were drawn under, if not the one asked for (a
  // configurator may clip it); the iteration continues from it.
  std::optional<std::vector<double>> applied_omega;
};

// The time split of a finished iteration, for samplers that report it.
struct IterationStats {
  uint64_t iteration = 0;
  double collection_s = 0, optimisation_s = 0, projection_s = 0, wall_s = 0;
  int projection_evaluations = 0;  // of the projection's objective
  // The learning curve (metrics.csv's figures; NaN where not known).
  double return_mean = NAN, reward_mean = NAN, j_exact = NAN, eta = NAN,
         kl = NAN, ess = NAN, primal = NAN;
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

  // Told after each iteration (the DDS sampler publishes the learner's status
  // with it).
  virtual void ReportIteration(const IterationStats&, const SampleStats&) {}
};

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_SAMPLER_H_
