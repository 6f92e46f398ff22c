#include "actor/join_health.h"

#include <spdlog/fmt/fmt.h>

namespace remps {

void JoinHealth::HeardLearner(const ParticipantId& learner) {
  if (!first_heard_) first_heard_ = clock_.Now();
  learner_ = learner;
}

void JoinHealth::HeardParameters(const ParticipantId& learner) {
  const std::lock_guard lock(mutex_);
  HeardLearner(learner);
  parameters_ = true;
}

void JoinHealth::HeardAssignment(const ParticipantId& learner, bool work) {
  const std::lock_guard lock(mutex_);
  HeardLearner(learner);
  assignments_ = true;
  if (work && !first_work_) first_work_ = clock_.Now();
}

void JoinHealth::SawUndecodable(uint64_t total) {
  const std::lock_guard lock(mutex_);
  undecodable_.Saw(total, clock_.Now());
}

void JoinHealth::HeardConfiguration() {
  const std::lock_guard lock(mutex_);
  configuration_ = true;
  waiting_for_configuration_since_.reset();
}

void JoinHealth::WaitingForConfiguration(bool waiting) {
  const std::lock_guard lock(mutex_);
  if (!waiting || configuration_) {
    waiting_for_configuration_since_.reset();
  } else if (!waiting_for_configuration_since_) {
    waiting_for_configuration_since_ = clock_.Now();
  }
}

void JoinHealth::SawWriter(Writer writer, bool reaches_learner,
                           bool acknowledged, bool wrote) {
  const std::lock_guard lock(mutex_);
  if (!learner_) return;  // nothing to reach yet
  WriterState& state = writer == Writer::kReports ? reports_ : batches_;
  if (reaches_learner) state.reached = true;
  if (state.healthy || !reaches_learner || !wrote) return;
  if (acknowledged) {
    state.healthy = true;
  } else if (!state.first_unacknowledged) {
    state.first_unacknowledged = clock_.Now();
  }
}

bool JoinHealth::Watching(Writer writer) const {
  const std::lock_guard lock(mutex_);
  return learner_ &&
         !(writer == Writer::kReports ? reports_ : batches_).healthy;
}

void JoinHealth::SawReportsUnheard(bool matched, bool acknowledged) {
  const std::lock_guard lock(mutex_);
  if (learner_ || !matched || acknowledged) {
    reports_unacknowledged_since_.reset();
  } else if (!reports_unacknowledged_since_) {
    reports_unacknowledged_since_ = clock_.Now();
  }
}

std::optional<ParticipantId> JoinHealth::learner() const {
  const std::lock_guard lock(mutex_);
  return learner_;
}

std::optional<std::string> JoinHealth::StalledWriter(
    const WriterState& state, const char* what,
    std::chrono::milliseconds ack_window, Clock::TimePoint now) const {
  if (state.healthy) return std::nullopt;
  if (!state.reached) {
    return fmt::format(
        "the learner has not matched this actor's {} {:g} s after it was "
        "heard",
        what, Seconds(options_.window));
  }
  if (state.first_unacknowledged &&
      now - *state.first_unacknowledged > ack_window) {
    return fmt::format(
        "the learner has acknowledged none of this actor's {} for {:g} s", what,
        Seconds(ack_window));
  }
  return std::nullopt;
}

std::optional<std::string> JoinHealth::Stalled() const {
  const std::lock_guard lock(mutex_);
  const Clock::TimePoint now = clock_.Now();
  const auto undecodable = undecodable_.Lasting(now);
  if (!(parameters_ && assignments_ && configuration_) && undecodable &&
      *undecodable > options_.window) {
    return fmt::format(
        "messages this participant has no key to decode have kept arriving "
        "for {:.0f} s",
        Seconds(*undecodable));
  }
  if (!learner_ && reports_unacknowledged_since_ &&
      now - *reports_unacknowledged_since_ > options_.window) {
    return fmt::format(
        "a matched reader has acknowledged none of this actor's reports for "
        "{:.0f} s, and nothing of the learner arrived",
        Seconds(now - *reports_unacknowledged_since_));
  }
  if (!first_heard_) return std::nullopt;
  const auto heard_for = now - *first_heard_;
  if (!parameters_ && first_work_ && now - *first_work_ > options_.window) {
    return fmt::format(
        "no parameters arrived {:g} s after the learner's first assignment",
        Seconds(options_.window));
  }
  const auto assignment_window = options_.window + options_.keepalive_period;
  if (!assignments_ && heard_for > assignment_window) {
    return fmt::format(
        "no assignment or keepalive arrived {:g} s after the learner's "
        "parameters",
        Seconds(assignment_window));
  }
  if (waiting_for_configuration_since_ &&
      now - *waiting_for_configuration_since_ > options_.window) {
    return fmt::format(
        "an assignment has waited {:g} s for a configuration that does not "
        "arrive",
        Seconds(options_.window));
  }
  if (heard_for > options_.window) {
    if (auto stalled =
            StalledWriter(reports_, "reports", options_.window, now)) {
      return stalled;
    }
    if (auto stalled =
            StalledWriter(batches_, "batches", 2 * options_.window, now)) {
      return stalled;
    }
  }
  return std::nullopt;
}

}  // namespace remps
