#include "configurator/configurator_role.h"

#include <spdlog/spdlog.h>

namespace remps {

using namespace std::chrono_literals;

Result<std::unique_ptr<ConfiguratorRole>> ConfiguratorRole::Create(
    Bus& bus, ConfigurationPolicy policy, ConfigurationHistory history,
    ApprovalBox approvals, const ConfiguratorRoleOptions& options,
    const Clock& clock) {
  auto role = std::unique_ptr<ConfiguratorRole>(
      new ConfiguratorRole(bus, std::move(policy), std::move(history),
                           std::move(approvals), options, clock));
  REMPS_ASSIGN_OR_RETURN(role->proposals_, bus.SubscribeProposals());
  REMPS_ASSIGN_OR_RETURN(role->decisions_, bus.PublishConfigurations());
  REMPS_ASSIGN_OR_RETURN(role->reports_, bus.PublishReports());
  REMPS_ASSIGN_OR_RETURN(
      role->watch_, RunWatch::Create(bus, options.run_id,
                                     options.learner_silence_limit, clock));
  REMPS_RETURN_IF_ERROR(role->RestorePreviousLife());
  return role;
}

ConfiguratorRole::ConfiguratorRole(Bus& bus, ConfigurationPolicy policy,
                                   ConfigurationHistory history,
                                   ApprovalBox approvals,
                                   const ConfiguratorRoleOptions& options,
                                   const Clock& clock)
    : bus_(bus),
      policy_(std::move(policy)),
      history_(std::move(history)),
      approvals_(std::move(approvals)),
      options_(options),
      clock_(clock),
      current_(options.initial_omega) {}

Status ConfiguratorRole::RestorePreviousLife() {
  if (!history_.last_applied()) return OkStatus();
  ConfigurationMessage previous = *history_.last_applied();
  previous.run_id = options_.run_id;
  current_ = previous.omega;
  last_version_ = previous.version;
  spdlog::info("restored configuration version {} from {}", previous.version,
               history_.path().string());
  return PublishWithRetry(*decisions_, previous, "the restored configuration",
                          [] { return false; });
}

Status ConfiguratorRole::Step() {
  watch_->Poll();
  if (options_.join_window) WatchJoin();
  PublishReportIfDue();
  if (awaiting_approval_) return CheckVerdict();
  while (auto delivery = proposals_->Take()) {
    if (!delivery->message || delivery->message->run_id != options_.run_id)
      continue;
    watch_->Heard();
    learner_ = delivery->sender;
    REMPS_RETURN_IF_ERROR(DecideOn(*delivery->message));
    if (awaiting_approval_) break;  // later proposals wait for the verdict
  }
  return OkStatus();
}

Status ConfiguratorRole::Run(const std::function<bool()>& stop) {
  while (!stop() && !StopReason() && !StalledJoin()) {
    REMPS_RETURN_IF_ERROR(Step());
    // Whatever arrived is taken at the next Step whether or not this wait saw
    // it arrive: a proposal delivered while this process was starting (a
    // restart) raises no new notification. While a verdict is awaited the
    // wait paces the polling of the operator's file.
    proposals_->WaitForData(awaiting_approval_ ? 200ms : 100ms);
  }
  return OkStatus();
}

void ConfiguratorRole::WatchJoin() {
  undecodable_.Saw(bus_.undecodable_messages(), clock_.Now());
  if (learner_ && first_decision_ && !decisions_work_) {
    decisions_work_ = decisions_->Reaches(*learner_) &&
                      decisions_->WaitForAcknowledgments(0ms).has_value();
  }
}

std::optional<std::string> ConfiguratorRole::StalledJoin() const {
  if (!options_.join_window) return std::nullopt;
  const Clock::TimePoint now = clock_.Now();
  const auto undecodable = undecodable_.Lasting(now);
  if (!watch_->heard() && undecodable && *undecodable > *options_.join_window) {
    return "messages this participant has no key to decode have kept "
           "arriving for " +
           std::to_string(static_cast<int>(Seconds(*undecodable))) + " s";
  }
  if (first_decision_ && !decisions_work_ &&
      now - *first_decision_ > *options_.join_window) {
    return "the learner has neither matched nor acknowledged this "
           "configurator's first decision " +
           std::to_string(static_cast<int>(Seconds(*options_.join_window))) +
           " s after it was published";
  }
  return std::nullopt;
}

Status ConfiguratorRole::DecideOn(const ConfigurationMessage& proposal) {
  ConfigurationMessage decision = Decide(policy_, proposal, current_);
  if (!options_.manual_approval ||
      decision.outcome == ConfigurationMessage::Outcome::kRejected)
    return Conclude(std::move(decision));
  const Status requested = approvals_.Request(decision);
  if (!requested) return requested;
  spdlog::info("configuration version {} waits for approval (remps approve)",
               decision.version);
  awaiting_approval_ = std::move(decision);
  last_decision_ = "waiting for approval of version " +
                   std::to_string(awaiting_approval_->version);
  PublishReport();
  return OkStatus();
}

Status ConfiguratorRole::CheckVerdict() {
  const auto verdict = approvals_.Verdict(awaiting_approval_->version);
  if (!verdict) return OkStatus();
  approvals_.Clear();
  ConfigurationMessage decision = std::move(*awaiting_approval_);
  awaiting_approval_.reset();
  if (!verdict->approved) {
    decision.outcome = ConfigurationMessage::Outcome::kRejected;
    decision.omega = current_;
    decision.reason = "rejected by the operator: " + verdict->reason;
  }
  return Conclude(std::move(decision));
}

Status ConfiguratorRole::Conclude(ConfigurationMessage decision) {
  if (decision.outcome != ConfigurationMessage::Outcome::kRejected)
    current_ = decision.omega;
  last_version_ = decision.version;
  REMPS_RETURN_IF_ERROR(history_.Append(decision));
  REMPS_RETURN_IF_ERROR(PublishWithRetry(
      *decisions_, decision, "a configuration decision", [] { return false; }));
  if (!first_decision_) first_decision_ = clock_.Now();
  switch (decision.outcome) {
    case ConfigurationMessage::Outcome::kApplied:
      ++applied_;
      break;
    case ConfigurationMessage::Outcome::kClipped:
      ++clipped_;
      break;
    case ConfigurationMessage::Outcome::kRejected:
      ++rejected_;
      break;
    case ConfigurationMessage::Outcome::kProposed:
      break;
  }
  last_decision_ = std::string(OutcomeName(decision.outcome)) + " version " +
                   std::to_string(decision.version) + ": " + decision.reason;
  PublishReport();
  return OkStatus();
}

void ConfiguratorRole::PublishReportIfDue() {
  if (!last_report_ || clock_.Now() - *last_report_ >= options_.report_period)
    PublishReport();
}

void ConfiguratorRole::PublishReport() {
  (void)reports_->Publish(
      ProcessReport{.run_id = options_.run_id,
                    .role = ProcessReport::Role::kConfigurator,
                    .iteration = last_version_.value_or(0),
                    .configuration_version = last_version_.value_or(0),
                    .message = last_decision_,
                    .applied = applied_,
                    .clipped = clipped_,
                    .rejected = rejected_,
                    .awaiting_approval = awaiting_approval_.has_value(),
                    .omega = current_});
  last_report_ = clock_.Now();
}

}  // namespace remps
