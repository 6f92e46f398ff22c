#include "actor/actor_role.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <thread>

namespace remps {

using namespace std::chrono_literals;

Result<std::unique_ptr<ActorRole>> ActorRole::Create(
    Bus& bus, std::unique_ptr<ActorCore> core, const ActorRoleOptions& options,
    const Clock& clock) {
  auto role = std::unique_ptr<ActorRole>(
      new ActorRole(bus, std::move(core), options, clock));
  role->self_ = bus.id();
  REMPS_ASSIGN_OR_RETURN(role->parameters_, bus.SubscribeParameters());
  REMPS_ASSIGN_OR_RETURN(role->configurations_, bus.SubscribeConfigurations());
  REMPS_ASSIGN_OR_RETURN(role->assignments_,
                         bus.SubscribeAssignmentsTo(options.actor_id));
  REMPS_ASSIGN_OR_RETURN(role->batches_, bus.PublishBatches());
  REMPS_ASSIGN_OR_RETURN(role->reports_, bus.PublishReports());
  REMPS_ASSIGN_OR_RETURN(
      role->watch_,
      RunWatch::Create(bus, options.run_id, options.learner_silence_limit,
                       clock, /*reports=*/false));
  if (options.join_health) {
    role->health_ = std::make_unique<JoinHealth>(*options.join_health, clock);
  }
  if (options.workers > 1) {
    if (!options.make_core) {
      return InvalidArgumentError("an actor with " +
                                  std::to_string(options.workers) +
                                  " workers needs a way to make their cores");
    }
    ActorRole* self = role.get();
    REMPS_ASSIGN_OR_RETURN(
        role->pool_,
        ActorWorkerPool::Create(
            options.workers, options.make_core,
            [self](const AssignmentMessage& assignment, BatchMessage& batch,
                   const Status& ran, double seconds) {
              self->Finished(assignment, batch, ran, seconds);
            }));
  } else if (options.workers < 1) {
    return InvalidArgumentError("an actor needs at least one worker, got " +
                                std::to_string(options.workers));
  }
  return role;
}

ActorRole::ActorRole(Bus& bus, std::unique_ptr<ActorCore> core,
                     const ActorRoleOptions& options, const Clock& clock)
    : bus_(bus),
      core_(std::move(core)),
      options_(options),
      clock_(clock),
      start_(clock.Now()),
      report_{.run_id = options.run_id,
              .role = ProcessReport::Role::kActor,
              .process_id = options.actor_id,
              .idle_share = 1,
              .message = "ready",
              .workers = static_cast<uint32_t>(std::max(options.workers, 1))} {}

Result<bool> ActorRole::Step() {
  watch_->Poll();
  TakeParameters();
  TakeConfigurations();
  TakeAssignments();
  if (dismissed_) return false;
  DropStaleAssignments();
  if (health_) {
    health_->WaitingForConfiguration(!pending_.empty() && parameters_held_ &&
                                     !configuration_held_);
    health_->SawUndecodable(bus_.undecodable_messages());
    WatchBatchWriter();
  }
  if (pool_) return StartReadyAssignments();
  const bool ready = !pending_.empty() && core_->Ready(pending_.front());
  UpdateReport(pending_.empty() ? "ready" : "simulating");
  if (!ready) return false;
  REMPS_RETURN_IF_ERROR(RunNextAssignment());
  return true;
}

Status ActorRole::Run(const std::function<bool()>& stop) {
  // The heartbeat, busy or not.
  std::jthread heartbeat([&](std::stop_token token) {
    while (!token.stop_requested() && !stop()) {
      PublishReport();
      std::this_thread::sleep_for(options_.report_period);
    }
  });
  while (!stop() && !StopReason() && !StalledJoin()) {
    REMPS_ASSIGN_OR_RETURN(const bool ran, Step());
    // Block rather than spin: an idle actor costs nothing. With every worker
    // busy, the next thing to do is to hand a queued assignment to the first
    // worker that finishes.
    if (pool_ && !pending_.empty() && pool_->busy() == pool_->size()) {
      pool_->WaitForIdle(50ms);
    } else if (!pending_.empty() && !core_->Ready(pending_.front())) {
      // Work that waits for its iteration's parameters or configuration,
      // which come on other topics: look again soon.
      parameters_->WaitForData(5ms);
    } else if (!ran) {
      assignments_->WaitForData(50ms);
    }
  }
  return OkStatus();
}

void ActorRole::TakeParameters() {
  while (auto delivery = parameters_->Take()) {
    if (!delivery->message || delivery->message->run_id != options_.run_id)
      continue;
    if (delivery->message->run_ended) {
      watch_->Ended("");
      continue;
    }
    watch_->Heard();
    if (health_) health_->HeardParameters(delivery->sender);
    const bool first = !core_->policy_version().has_value();
    const Status applied = core_->SetParameters(*delivery->message);
    if (applied) parameters_held_ = *delivery->message;
    if (!applied) {
      spdlog::warn("parameters rejected: {}", applied.error().message());
    } else if (first) {
      spdlog::info("joined run {} at parameters version {}", options_.run_id,
                   delivery->message->version);
    }
  }
}

void ActorRole::TakeConfigurations() {
  while (auto delivery = configurations_->Take()) {
    const auto& message = delivery->message;
    if (!message || message->run_id != options_.run_id ||
        message->outcome == ConfigurationMessage::Outcome::kRejected)
      continue;
    const Status applied = core_->SetConfiguration(*message);
    if (applied) configuration_held_ = *message;
    if (applied && health_) health_->HeardConfiguration();
    if (!applied)
      spdlog::warn("configuration rejected: {}", applied.error().message());
  }
}

void ActorRole::TakeAssignments() {
  while (auto delivery = assignments_->Take()) {
    const auto& message = delivery->message;
    if (!message || message->run_id != options_.run_id) continue;
    watch_->Heard();
    if (health_) {
      health_->HeardAssignment(delivery->sender,
                               message->actor_id == options_.actor_id &&
                                   !message->granted && !message->dismissed);
    }
    if (message->actor_id != options_.actor_id || message->granted) continue;
    if (!message->dismissed) {
      pending_.push_back(*message);
    } else if (*message->dismissed == self_) {
      pending_.clear();
      dismissed_ = "actor id " + std::to_string(options_.actor_id) +
                   " is used by another live process of run " +
                   options_.run_id +
                   "; the learner told this one to exit (give every actor "
                   "its own --actor-id)";
    }
  }
}

void ActorRole::DropStaleAssignments() {
  const auto held = core_->policy_version();
  while (!pending_.empty() && held && pending_.front().policy_version < *held)
    pending_.pop_front();
}

Status ActorRole::RunNextAssignment() {
  const auto work_start = clock_.Now();
  const AssignmentMessage assignment = std::move(pending_.front());
  pending_.pop_front();
  const Status ran = core_->Run(assignment, batch_);
  if (ran) REMPS_RETURN_IF_ERROR(PublishBatch(batch_));
  Finished(assignment, batch_, ran, Seconds(clock_.Now() - work_start));
  UpdateReport(pending_.empty() ? "ready" : "simulating");
  return OkStatus();
}

Result<bool> ActorRole::StartReadyAssignments() {
  {
    const std::lock_guard lock(stats_mutex_);
    if (publish_failure_) return std::unexpected(*publish_failure_);
  }
  bool started = false;
  while (!pending_.empty() && core_->Ready(pending_.front()) &&
         parameters_held_ && configuration_held_ &&
         pool_->TryStart(pending_.front(), *parameters_held_,
                         *configuration_held_)) {
    pending_.pop_front();
    started = true;
  }
  UpdateReport(pending_.empty() && pool_->busy() == 0 ? "ready" : "simulating");
  return started;
}

void ActorRole::Finished(const AssignmentMessage& assignment,
                         BatchMessage& batch, const Status& ran,
                         double seconds) {
  // The one-worker path published before calling this; workers publish here.
  Status published = OkStatus();
  if (ran && pool_) published = PublishBatch(batch);
  const std::lock_guard lock(stats_mutex_);
  busy_s_ += seconds;
  if (!published) {
    if (!publish_failure_) publish_failure_ = published.error();
    return;
  }
  if (ran) {
    transitions_ += batch.batch.size();
    episodes_ += assignment.episode_ids.size();
    failure_.clear();
  } else {
    spdlog::warn("assignment failed: {}", ran.error().message());
    failure_ = ran.error().message();
    failed_iteration_ = assignment.iteration;
  }
}

Status ActorRole::PublishBatch(BatchMessage& batch) {
  const std::lock_guard lock(publish_mutex_);
  batch.sequence_number = next_sequence_++;
  return PublishWithRetry(*batches_, batch, "a batch", [] { return false; });
}

void ActorRole::UpdateReport(const char* state) {
  const double elapsed = Seconds(clock_.Now() - start_);
  const double workers = report_.workers;  // fixed at creation
  const std::scoped_lock lock(stats_mutex_, report_mutex_);
  report_.policy_version = core_->policy_version().value_or(0);
  report_.configuration_version = core_->configuration_version().value_or(0);
  report_.transitions = transitions_;
  report_.episodes = episodes_;
  // The process's rate with every worker busy, and the share of worker time
  // spent waiting: what the learner sizes deadlines and spreads work by.
  report_.transitions_per_second =
      busy_s_ > 0 ? transitions_ / busy_s_ * workers : 0;
  report_.idle_share =
      elapsed > 0 ? std::max(0.0, 1 - busy_s_ / (elapsed * workers)) : 1;
  // A failure stays in the reports until an assignment succeeds.
  if (failure_.empty()) {
    report_.message = state;
  } else {
    report_.message = std::string(kActorFailurePrefix) + failure_;
    report_.iteration = failed_iteration_;
  }
}

ProcessReport ActorRole::Report() const {
  // Read at every report, not at UpdateReport(): the count moves while an
  // assignment runs, which is what it is for.
  const uint64_t steps =
      core_->steps_simulated() + (pool_ ? pool_->steps_simulated() : 0);
  const std::lock_guard lock(report_mutex_);
  ProcessReport report = report_;
  report.steps_simulated = steps;
  return report;
}

void ActorRole::WatchBatchWriter() {
  const std::optional<ParticipantId> learner = health_->learner();
  if (!learner || !health_->Watching(JoinHealth::Writer::kBatches)) return;
  const std::lock_guard lock(publish_mutex_);
  health_->SawWriter(JoinHealth::Writer::kBatches, batches_->Reaches(*learner),
                     batches_->WaitForAcknowledgments(0ms).has_value(),
                     next_sequence_ > 0);
}

void ActorRole::PublishReport() {
  if (health_) {
    const std::optional<ParticipantId> learner = health_->learner();
    if (!learner) {
      health_->SawReportsUnheard(
          reports_->Matched(),
          reports_->WaitForAcknowledgments(0ms).has_value());
    } else if (health_->Watching(JoinHealth::Writer::kReports)) {
      health_->SawWriter(
          JoinHealth::Writer::kReports, reports_->Reaches(*learner),
          reports_->WaitForAcknowledgments(0ms).has_value(), reported_);
    }
  }
  (void)reports_->Publish(Report());
  reported_ = true;
}

}  // namespace remps
