// Simulating a Conf-MDP under a policy into a TransitionBatch.
//
// Episodes are the unit of reproducibility: episode `e` of a sample set draws
// all its randomness (initial state, actions, dynamics) from
// Rng(EpisodeSeed(seed, e)), so its transitions do not depend on which thread
// or process simulated it, or on what ran before. The distributed runtime hands
// out episode indices; assembling the sample set in index order then reproduces
// a single-process run exactly.
//
// A RolloutWorker owns one environment and one policy (clones; not shared) and
// the observation buffers, so RunEpisode() does not allocate.

#ifndef REMPS_COMMON_ROLLOUT_ROLLOUT_H_
#define REMPS_COMMON_ROLLOUT_ROLLOUT_H_

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "common/cmdp/conf_mdp.h"
#include "common/policy/policy.h"
#include "common/rollout/transition_batch.h"

namespace remps {

// The seed of the sample set of iteration `iteration` of the run seeded by
// `run_seed`.
inline uint64_t IterationSeed(uint64_t run_seed, uint64_t iteration) {
  return DeriveSeed(run_seed, {0x17e5a11ULL, iteration});
}

// The seed of episode `episode` of the sample set seeded by `seed`.
inline uint64_t EpisodeSeed(uint64_t seed, uint64_t episode) {
  return DeriveSeed(seed, {episode});
}

struct EpisodeResult {
  size_t steps = 0;
  double total_reward = 0;
  bool finished = false;  // false: cut by the batch's capacity
};

// Summary of a FillBatch() call.
struct RolloutStats {
  size_t transitions = 0;
  size_t episodes_started = 0;
  size_t episodes_finished = 0;
  double finished_return_sum = 0;  // over finished episodes
  size_t finished_length_sum = 0;
  double reward_sum = 0;  // over all transitions
};

class RolloutWorker {
 public:
  // Fails if the policy's state or action dimension does not match the
  // environment.
  static Result<RolloutWorker> Create(std::unique_ptr<ConfMdp> env,
                                      std::unique_ptr<Policy> policy);

  ConfMdp& env() { return *env_; }
  Policy& policy() { return *policy_; }

  // From now on every step simulated adds one to `*steps` (nullptr: none),
  // which another thread may read: an actor's progress within an assignment,
  // for a learner that must tell a slow simulator from a stuck one. This
  // worker must be the counter's only writer (the add is a plain store).
  void CountStepsIn(std::atomic<uint64_t>* steps) { steps_ = steps; }

  // Simulates one episode with Rng(episode_seed), appending to `batch` until
  // the episode ends or the batch is full (then the last transition is marked
  // kBudgetCut). Precondition: batch dims match and the batch is not full.
  // Fails only if the environment does (ConfMdp::status()); the batch then
  // holds none of the episode's transitions.
  Result<EpisodeResult> RunEpisode(uint64_t episode_seed, uint64_t episode_id,
                                   TransitionBatch& batch);

  // Runs episodes first_episode, first_episode + 1, … until the batch is full.
  // Fails as RunEpisode() does, keeping the episodes completed before.
  Result<RolloutStats> FillBatch(uint64_t seed, uint64_t first_episode,
                                 TransitionBatch& batch);

 private:
  RolloutWorker(std::unique_ptr<ConfMdp> env, std::unique_ptr<Policy> policy);

  std::unique_ptr<ConfMdp> env_;
  std::unique_ptr<Policy> policy_;
  std::vector<double> observation_, next_observation_, action_;
  std::atomic<uint64_t>* steps_ = nullptr;
};

}  // namespace remps

#endif  // REMPS_COMMON_ROLLOUT_ROLLOUT_H_
