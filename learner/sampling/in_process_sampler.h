// The in-process sampler: `num_threads` rollout workers claim blocks of
// consecutive episode indices (about 512 transitions' worth at the last mean
// episode length, at most 64 episodes), simulate each episode into their own
// buffer, and the sample set is assembled in episode order — so the result is
// identical for any number of threads and any block size. A thread stops
// claiming once the completed prefix of episodes covers the budget; at most
// num_threads blocks of episodes are simulated and discarded. With an episode
// limit n, the set is episodes 0 … n−1 in full (the caller sizes the budget so
// that they fit). A collection in which no lane steps for the stall limit
// (a hung environment step) is ended by a StepWatchdog.

#ifndef REMPS_LEARNER_RUNNER_IN_PROCESS_SAMPLER_H_
#define REMPS_LEARNER_RUNNER_IN_PROCESS_SAMPLER_H_

#include <memory>
#include <vector>

#include "common/cmdp/conf_mdp.h"
#include "common/policy/policy.h"
#include "learner/sampling/sampler.h"
#include "learner/sampling/step_watchdog.h"

namespace remps {

// What ends a collection that has stopped stepping (step_watchdog.h).
struct StallBound {
  std::chrono::milliseconds limit = kDefaultProgressTimeout;
  StepWatchdog::OnStall on_stall = StepWatchdog::ExitOnStall;
};

class InProcessSampler final : public Sampler {
 public:
  // Clones the prototypes once per thread (in that thread). Fails if the policy
  // does not fit the environment or num_threads is outside [1, 1024].
  // max_episodes = 0: no episode limit.
  static Result<std::unique_ptr<InProcessSampler>> Create(
      const ConfMdp& env, const Policy& policy, uint64_t run_seed,
      int num_threads, uint64_t max_episodes = 0, StallBound stall = {});

  Result<SampleStats> Collect(std::span<const double> theta,
                              std::span<const double> omega, uint64_t iteration,
                              TransitionBatch& out) override;

 private:
  // One thread's worker and the buffer it simulates into. Built by the thread
  // that runs it, so that its small per-step buffers (the worker's, the
  // policy's, the environment's, the batch's counters) come from that thread's
  // malloc arena: built by one thread, two lanes' hot fields shared cache
  // lines, and two threads collected slower than one.
  struct Lane {
    RolloutWorker worker;
    TransitionBatch buffer;
  };

  InProcessSampler(std::unique_ptr<ConfMdp> env, std::unique_ptr<Policy> policy,
                   int num_threads, uint64_t run_seed, uint64_t max_episodes,
                   StallBound stall);
  // Lane `index` ready to simulate into a buffer of `capacity` transitions:
  // built on first use, its buffer regrown if too small.
  Result<Lane*> ReadyLane(size_t index, int state_dim, int action_dim,
                          size_t capacity);

  std::unique_ptr<ConfMdp> env_;  // prototypes of the lanes' clones
  std::unique_ptr<Policy> policy_;
  std::vector<std::unique_ptr<Lane>> lanes_;  // one per thread
  uint64_t run_seed_;
  int max_episode_steps_;
  uint64_t max_episodes_;  // 0: none
  // Of the last sample set; sizes the episode claims. At first the longest.
  double mean_episode_length_;
  StepWatchdog watchdog_;  // one step counter per lane
};

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_IN_PROCESS_SAMPLER_H_
