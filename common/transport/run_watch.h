// What a role (an actor, the configurator) knows of its run's learner, so that
// it never outlives the run: the learner's last report says the run ended, or
// no learner of the run has been heard of for a bounded time (a learner that
// died, or a role started with the wrong run id). Reports of the learner and
// whatever else the role receives from it count as hearing from it.
//
// Thread safety: one thread.

#ifndef REMPS_COMMON_TRANSPORT_RUN_WATCH_H_
#define REMPS_COMMON_TRANSPORT_RUN_WATCH_H_

#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "common/base/clock.h"
#include "common/transport/bus.h"

namespace remps {

// How long a role waits to hear of its learner before it exits. A learner
// reports at least once per iteration and every second while it waits.
inline constexpr std::chrono::seconds kDefaultLearnerSilenceLimit{60};

class RunWatch {
 public:
  // With `reports`, subscribes to the reports on `bus` (which must outlive
  // the watch): the learner's reports, every second while it waits, count as
  // hearing from it, and a silence after it was heard ends the role too.
  // Without, only the role's own traffic (Heard, Ended) does, and only a
  // learner never heard of ends the role — actors use this: the report topic
  // would bring each of them every other actor's heartbeat.
  static Result<std::unique_ptr<RunWatch>> Create(
      Bus& bus, std::string run_id, std::chrono::milliseconds silence_limit,
      const Clock& clock = SteadyClock(), bool reports = true);

  // Takes the reports that arrived.
  void Poll();
  // Something else of the learner's arrived (parameters, an assignment).
  void Heard() {
    last_heard_ = clock_.Now();
    learner_seen_ = true;
  }
  // The learner announced the end of the run on another topic.
  void Ended(std::string how) {
    Heard();
    ended_ = std::move(how);
  }

  // Whether the learner was heard at all.
  bool heard() const { return learner_seen_; }

  // Why the role should stop (the run ended, or the learner is silent), or
  // nothing: the message is the role's last log line.
  std::optional<std::string> StopReason() const;

 private:
  RunWatch(std::string run_id, std::chrono::milliseconds silence_limit,
           const Clock& clock)
      : run_id_(std::move(run_id)),
        silence_limit_(silence_limit),
        clock_(clock),
        last_heard_(clock.Now()) {}

  std::string run_id_;
  std::chrono::milliseconds silence_limit_;
  const Clock& clock_;
  std::unique_ptr<Subscriber<ProcessReport>> reports_;
  Clock::TimePoint last_heard_;
  bool learner_seen_ = false;
  std::optional<std::string> ended_;  // the learner's last word
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_RUN_WATCH_H_
