// The configurator's part in a run, over the bus: the only process that
// changes the environment configuration. It decides on each proposal of the
// learner (configuration_policy.h) — applied, clipped or rejected — optionally
// waits for an operator's verdict (approval_box.h), records the decision
// (configuration_history.h) and publishes it. On start it republishes the last
// applied configuration of a previous life, so that a restarted configurator
// keeps the configuration in force. Its report says what it did last, or that
// it waits for approval.
//
// Step() is one round and never blocks; Run() loops over it. Thread safety:
// one thread.

#ifndef REMPS_CONFIGURATOR_CONFIGURATOR_ROLE_H_
#define REMPS_CONFIGURATOR_CONFIGURATOR_ROLE_H_

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/base/clock.h"
#include "common/transport/bus.h"
#include "common/transport/run_watch.h"
#include "common/transport/undecodable_streak.h"
#include "configurator/approval_box.h"
#include "configurator/configuration_history.h"
#include "configurator/configuration_policy.h"

namespace remps {

struct ConfiguratorRoleOptions {
  std::string run_id;
  // The configuration in force before any decision (the config's ω_0).
  std::vector<double> initial_omega;
  // Decisions wait for an operator's verdict (configurator.manual_approval).
  bool manual_approval = false;
  std::chrono::milliseconds report_period{500};
  // Run() ends when no learner of the run was heard of for this long.
  std::chrono::milliseconds learner_silence_limit = kDefaultLearnerSilenceLimit;
  // Watch how the participant joined (a secured bus: its handshake can lose
  // an endpoint's key material, docs/security.md): the join stalled when
  // messages it cannot decode keep arriving for `join_window` before the
  // learner was heard, or when the learner has neither matched nor
  // acknowledged the first decision `join_window` after it was published.
  // Nothing: not watched.
  std::optional<std::chrono::milliseconds> join_window;
};

class ConfiguratorRole {
 public:
  // `approvals` is used only with manual approval. The bus must outlive the
  // role.
  static Result<std::unique_ptr<ConfiguratorRole>> Create(
      Bus& bus, ConfigurationPolicy policy, ConfigurationHistory history,
      ApprovalBox approvals, const ConfiguratorRoleOptions& options,
      const Clock& clock = SteadyClock());

  // One round: publishes the report when due, then either looks for the
  // verdict on the decision waiting for approval or decides on the proposals
  // that arrived. Fails only if a decision cannot be recorded or published.
  Status Step();

  // Steps until `stop()` or StopReason().
  Status Run(const std::function<bool()>& stop);

  // Why the configurator should stop on its own: its run ended, or its
  // learner is silent (run_watch.h); nothing while the run goes on.
  std::optional<std::string> StopReason() const { return watch_->StopReason(); }
  // With `join_window`: why the join stalled, which ends Run() (the cure is a
  // new participant); nothing while it works or is not watched.
  std::optional<std::string> StalledJoin() const;

  const std::vector<double>& current() const { return current_; }
  // The decision waiting for an operator's verdict, if any.
  const std::optional<ConfigurationMessage>& awaiting_approval() const {
    return awaiting_approval_;
  }

 private:
  ConfiguratorRole(Bus& bus, ConfigurationPolicy policy,
                   ConfigurationHistory history, ApprovalBox approvals,
                   const ConfiguratorRoleOptions& options, const Clock& clock);
  // Shows the join watch what the bus and the decision writer do.
  void WatchJoin();

  Status RestorePreviousLife();
  Status DecideOn(const ConfigurationMessage& proposal);
  Status CheckVerdict();
  // Records, applies and publishes a final decision.
  Status Conclude(ConfigurationMessage decision);
  void PublishReportIfDue();
  void PublishReport();

  Bus& bus_;
  ConfigurationPolicy policy_;
  ConfigurationHistory history_;
  ApprovalBox approvals_;
  ConfiguratorRoleOptions options_;
  const Clock& clock_;
  std::unique_ptr<Subscriber<ConfigurationMessage>> proposals_;
  std::unique_ptr<Publisher<ConfigurationMessage>> decisions_;
  std::unique_ptr<Publisher<ProcessReport>> reports_;
  std::unique_ptr<RunWatch> watch_;
  std::vector<double> current_;
  std::optional<uint64_t> last_version_;
  std::optional<ConfigurationMessage> awaiting_approval_;
  std::string last_decision_ = "no proposal yet";
  uint64_t applied_ = 0, clipped_ = 0,
           rejected_ = 0;  // decided by this process
  std::optional<Clock::TimePoint> last_report_;
  // The join watch (with options_.join_window).
  UndecodableStreak undecodable_{kUndecodableGap};
  std::optional<ParticipantId> learner_;  // the proposals' sender
  std::optional<Clock::TimePoint> first_decision_;
  bool decisions_work_ = false;
};

}  // namespace remps

#endif  // REMPS_CONFIGURATOR_CONFIGURATOR_ROLE_H_
