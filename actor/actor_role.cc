#include "actor/actor_role.h"

#include <spdlog/spdlog.h>

#include <thread>

namespace remps {

using namespace std::chrono_literals;

Result<std::unique_ptr<ActorRole>> ActorRole::Create(
    Bus& bus, std::unique_ptr<ActorCore> core, const ActorRoleOptions& options,
    const Clock& clock) {
  auto role = std::unique_ptr<ActorRole>(
      new ActorRole(std::move(core), options, clock));
  role->self_ = bus.id();
  REMPS_ASSIGN_OR_RETURN(role->parameters_, bus.SubscribeParameters());
  REMPS_ASSIGN_OR_RETURN(role->configurations_, bus.SubscribeConfigurations());
  REMPS_ASSIGN_OR_RETURN(role->assignments_, bus.SubscribeAssignments());
  REMPS_ASSIGN_OR_RETURN(role->batches_, bus.PublishBatches());
  REMPS_ASSIGN_OR_RETURN(role->reports_, bus.PublishReports());
  REMPS_ASSIGN_OR_RETURN(
      role->watch_,
      RunWatch::Create(bus, options.run_id, options.learner_silence_limit,
                       clock, /*reports=*/false));
  return role;
}

ActorRole::ActorRole(std::unique_ptr<ActorCore> core,
                     const ActorRoleOptions& options, const Clock& clock)
    : core_(std::move(core)),
      options_(options),
      clock_(clock),
      start_(clock.Now()),
      report_{.run_id = options.run_id,
              .role = ProcessReport::Role::kActor,
              .process_id = options.actor_id,
              .idle_share = 1,
              .message = "ready"} {}

Result<bool> ActorRole::Step() {
  watch_->Poll();
  TakeParameters();
  TakeConfigurations();
  TakeAssignments();
  if (dismissed_) return false;
  DropStaleAssignments();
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
  while (!stop() && !StopReason()) {
    REMPS_ASSIGN_OR_RETURN(const bool ran, Step());
    // Block on the assignment stream rather than spin: an idle actor costs
    // nothing.
    if (!ran) assignments_->WaitForData(50ms);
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
    const bool first = !core_->policy_version().has_value();
    const Status applied = core_->SetParameters(*delivery->message);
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
    if (!applied)
      spdlog::warn("configuration rejected: {}", applied.error().message());
  }
}

void ActorRole::TakeAssignments() {
  while (auto delivery = assignments_->Take()) {
    const auto& message = delivery->message;
    if (!message || message->run_id != options_.run_id) continue;
    watch_->Heard();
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
  if (ran) {
    REMPS_RETURN_IF_ERROR(
        PublishWithRetry(*batches_, batch_, "a batch", [] { return false; }));
    transitions_ += batch_.batch.size();
    episodes_ += assignment.episode_ids.size();
    failure_.clear();
  } else {
    spdlog::warn("assignment failed: {}", ran.error().message());
    failure_ = ran.error().message();
    failed_iteration_ = assignment.iteration;
  }
  busy_s_ += Seconds(clock_.Now() - work_start);
  UpdateReport(pending_.empty() ? "ready" : "simulating");
  return OkStatus();
}

void ActorRole::UpdateReport(const char* state) {
  const double elapsed = Seconds(clock_.Now() - start_);
  const std::lock_guard lock(report_mutex_);
  report_.policy_version = core_->policy_version().value_or(0);
  report_.configuration_version = core_->configuration_version().value_or(0);
  report_.transitions = transitions_;
  report_.episodes = episodes_;
  report_.transitions_per_second = busy_s_ > 0 ? transitions_ / busy_s_ : 0;
  report_.idle_share = elapsed > 0 ? 1 - busy_s_ / elapsed : 1;
  // A failure stays in the reports until an assignment succeeds.
  if (failure_.empty()) {
    report_.message = state;
  } else {
    report_.message = std::string(kActorFailurePrefix) + failure_;
    report_.iteration = failed_iteration_;
  }
}

ProcessReport ActorRole::Report() const {
  const std::lock_guard lock(report_mutex_);
  return report_;
}

void ActorRole::PublishReport() { (void)reports_->Publish(Report()); }

}  // namespace remps
