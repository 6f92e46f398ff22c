// The actor's part in a run, over the bus: it applies the parameters the
// learner publishes and the configurations the configurator applies (never
// older versions than it holds), queues the assignments addressed to its id,
// runs each once it holds the assignment's versions (ActorCore) and publishes
// the batch. Its report — versions, transitions, rates, idle share — is its
// heartbeat: the learner presumes an actor silent for a second dead.
//
// Step() is one round of that and never blocks longer than a simulation; Run()
// loops over it, and publishes the report from a thread of its own so that a
// long assignment (an environment in another process) does not silence it.
// Tests drive Step() and PublishReport() from one thread with a ManualClock.
//
// With `workers` > 1 the role runs up to that many assignments at once on an
// ActorWorkerPool (one core per worker, made by `make_core`): Step() then
// hands ready assignments to idle workers and returns, and the workers publish
// their batches. Its own core still checks every message before any worker
// applies it. Batches carry one sequence of numbers per actor id, in the order
// they are published, as the learner requires.
//
// Thread safety: Step() and Run() from one thread; PublishReport() and
// Report() from any.

#ifndef REMPS_ACTOR_ACTOR_ROLE_H_
#define REMPS_ACTOR_ACTOR_ROLE_H_

#include <chrono>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "actor/actor_core.h"
#include "actor/actor_worker_pool.h"
#include "actor/join_health.h"
#include "common/base/clock.h"
#include "common/transport/bus.h"
#include "common/transport/run_watch.h"

namespace remps {

struct ActorRoleOptions {
  std::string run_id;
  uint32_t actor_id = 0;
  // How often Run() publishes the report.
  std::chrono::milliseconds report_period{200};
  // Run() ends when no learner of the run was heard of for this long.
  std::chrono::milliseconds learner_silence_limit = kDefaultLearnerSilenceLimit;
  // Rollout workers (≥ 1); more than one needs `make_core`.
  int workers = 1;
  ActorWorkerPool::MakeCore make_core;
  // Watch how the participant joined (join_health.h): a secured bus's
  // handshake can leave one stream dark. Nothing: not watched.
  std::optional<JoinHealthOptions> join_health;
};

class ActorRole {
 public:
  // Subscribes and makes the publishers on `bus`, which must outlive the role.
  static Result<std::unique_ptr<ActorRole>> Create(
      Bus& bus, std::unique_ptr<ActorCore> core,
      const ActorRoleOptions& options, const Clock& clock = SteadyClock());

  // One round: takes what arrived, runs at most one ready assignment and
  // publishes its batch. Returns whether it ran one; fails only if the batch
  // could not be published (PublishWithRetry).
  Result<bool> Step();

  // Steps until `stop()` or StopReason(), waiting on the assignment stream
  // while idle.
  Status Run(const std::function<bool()>& stop);

  // Why the actor should stop on its own: its run ended, its learner is
  // silent (run_watch.h), or the learner dismissed it because another live
  // process uses its actor id; nothing while the run goes on.
  std::optional<std::string> StopReason() const {
    return dismissed_ ? dismissed_ : watch_->StopReason();
  }

  // With `join_health`: the stream of the run this participant's join left
  // dark (join_health.h), which ends Run(); the cure is a new participant
  // (common/transport/rejoining_session.h). Nothing while every stream works or
  // is not watched.
  std::optional<std::string> StalledJoin() const {
    return health_ ? health_->Stalled() : std::nullopt;
  }
  ProcessReport Report() const;
  // Publishes Report(); advisory (bus.h), so a failure is ignored.
  void PublishReport();

  // Assignments received and not started yet.
  size_t pending() const { return pending_.size(); }
  // Assignments running on workers (0 with one worker, between Steps).
  int running() const { return pool_ ? pool_->busy() : 0; }

 private:
  ActorRole(Bus& bus, std::unique_ptr<ActorCore> core,
            const ActorRoleOptions& options, const Clock& clock);

  void TakeParameters();
  void TakeConfigurations();
  void TakeAssignments();
  // Drops assignments older than the parameters held: their iteration ended.
  void DropStaleAssignments();
  Status RunNextAssignment();
  // With workers: starts ready assignments on idle workers; whether it
  // started one. Fails with the first batch a worker could not publish.
  Result<bool> StartReadyAssignments();
  // A worker's assignment has run (on its thread): publishes its batch and
  // counts it.
  void Finished(const AssignmentMessage& assignment, BatchMessage& batch,
                const Status& ran, double seconds);
  // Publishes a batch under the next sequence number.
  Status PublishBatch(BatchMessage& batch);
  void UpdateReport(const char* state);
  // Shows join_health what the batch writer does (main thread).
  void WatchBatchWriter();

  Bus& bus_;
  std::unique_ptr<ActorCore> core_;
  ActorRoleOptions options_;
  const Clock& clock_;
  std::unique_ptr<Subscriber<ParameterMessage>> parameters_;
  std::unique_ptr<Subscriber<ConfigurationMessage>> configurations_;
  std::unique_ptr<Subscriber<AssignmentMessage>> assignments_;
  std::unique_ptr<Publisher<BatchMessage>> batches_;
  std::unique_ptr<Publisher<ProcessReport>> reports_;
  std::unique_ptr<RunWatch> watch_;
  std::unique_ptr<JoinHealth> health_;  // with options_.join_health
  bool reported_ = false;               // the heartbeat thread's
  ParticipantId self_{};                // this process on the bus
  std::optional<std::string> dismissed_;
  std::deque<AssignmentMessage> pending_;
  BatchMessage batch_;  // reused by every assignment (one worker)
  // The last messages core_ accepted: what the workers apply.
  std::optional<ParameterMessage> parameters_held_;
  std::optional<ConfigurationMessage> configuration_held_;
  Clock::TimePoint start_;
  std::mutex publish_mutex_;  // guards batches_ and next_sequence_
  uint64_t next_sequence_ = 0;
  mutable std::mutex stats_mutex_;  // guards the counters below
  uint64_t transitions_ = 0, episodes_ = 0;
  double busy_s_ = 0;  // summed over workers
  // Why the last assignment failed (empty once one succeeds), and its
  // iteration: the reports carry it, so the learner can tell when every
  // actor fails.
  std::string failure_;
  uint64_t failed_iteration_ = 0;
  // The first batch a worker could not publish: ends the role.
  std::optional<Error> publish_failure_;
  mutable std::mutex report_mutex_;
  ProcessReport report_;  // guarded by report_mutex_
  // With workers > 1. Last, so that its threads end before anything they use.
  std::unique_ptr<ActorWorkerPool> pool_;
};

}  // namespace remps

#endif  // REMPS_ACTOR_ACTOR_ROLE_H_
