// The actor's transport-free core: it holds the latest policy parameters and
// applied configuration with their versions, and turns a work assignment into
// one batch of the assigned episodes. Episode e of iteration k is seeded with
// EpisodeSeed(IterationSeed(run seed, k), e) — exactly as the in-process
// sampler does — so a distributed run reproduces an in-process one whatever
// actor simulates what.

#ifndef REMPS_ACTOR_ACTOR_CORE_H_
#define REMPS_ACTOR_ACTOR_CORE_H_

#include <atomic>
#include <memory>
#include <optional>

#include "common/rollout/rollout.h"
#include "common/transport/messages.h"
#include "experiment.pb.h"

namespace remps {

class ActorCore {
 public:
  static Result<std::unique_ptr<ActorCore>> Create(
      const config::ExperimentConfig& config, std::string run_id,
      uint32_t actor_id);

  // Apply messages of this run; they fail (leaving the state) on invalid
  // values and on versions older than the one held: a delayed sample of a
  // dead writer (a configurator restarted) must not take the actor back.
  Status SetParameters(const ParameterMessage& parameters);
  Status SetConfiguration(const ConfigurationMessage& configuration);

  std::optional<uint64_t> policy_version() const { return policy_version_; }
  // Steps simulated so far, those of the assignment running included; may be
  // read from any thread.
  uint64_t steps_simulated() const {
    return steps_.load(std::memory_order_relaxed);
  }
  std::optional<uint64_t> configuration_version() const {
    return configuration_version_;
  }

  // True if the assignment's versions are the ones held now.
  bool Ready(const AssignmentMessage& assignment) const;

  // Simulates the assigned episodes into `out`, whose batch storage is reused
  // when it is large enough (an actor runs thousands of assignments; fresh
  // storage for each would cost more than the simulation). Fails, leaving
  // `out` unspecified, unless Ready(assignment).
  Status Run(const AssignmentMessage& assignment, BatchMessage& out);

 private:
  ActorCore(RolloutWorker worker, std::string run_id, uint32_t actor_id,
            uint64_t seed, int max_episode_steps);

  RolloutWorker worker_;
  std::string run_id_;
  uint32_t actor_id_;
  uint64_t seed_;
  int max_episode_steps_;
  uint64_t next_sequence_ = 0;
  std::optional<uint64_t> policy_version_, configuration_version_;
  std::atomic<uint64_t> steps_{0};
};

}  // namespace remps

#endif  // REMPS_ACTOR_ACTOR_CORE_H_
