// Whether an actor's participant joined its run completely. Fast DDS 2.9's
// secured handshake now and then loses the key material of one endpoint when
// participants join at once (docs/security.md, "Known limitations"): that
// endpoint's messages never arrive while every other endpoint's do. Seen from
// the actor, one stream of the run stays dark although the learner is heard:
//   - the learner's parameters never arrive while its assignments (or
//     keepalives) do, or its assignments never arrive while its parameters do;
//   - an assignment waits for a configuration that never arrives;
//   - the learner never matches one of the actor's writers (reports,
//     batches), or never acknowledges what it wrote.
// Stalled() names the dark stream once it has been dark for `window` after
// the learner was first heard (assignments: `window` plus the learner's
// keepalive period, the longest a healthy learner is silent on them; batch
// acknowledgments: twice `window`, for a learner that is slow to read). Only
// the start is checked: a stream that worked once is not checked again, and
// nothing is checked before the learner is heard (it may not have started).
// The cure is a new participant: a new handshake (actor_session.h).
//
// Transport-free: the role feeds it what it sees on the bus.
// Thread safety: every method may be called from any thread.
#ifndef REMPS_ACTOR_JOIN_HEALTH_H_
#define REMPS_ACTOR_JOIN_HEALTH_H_

#include <chrono>
#include <mutex>
#include <optional>
#include <string>

#include "common/base/clock.h"
#include "common/transport/messages.h"

namespace remps {

struct JoinHealthOptions {
  std::chrono::milliseconds window{5000};
  std::chrono::milliseconds keepalive_period{5000};
};

class JoinHealth {
 public:
  enum class Writer { kReports, kBatches };

  JoinHealth(const JoinHealthOptions& options, const Clock& clock)
      : options_(options), clock_(clock) {}

  // Something of the learner arrived, from participant `learner`.
  void HeardParameters(const ParticipantId& learner);
  void HeardAssignment(const ParticipantId& learner);
  void HeardConfiguration();
  // Whether an assignment is held back because no configuration arrived.
  void WaitingForConfiguration(bool waiting);
  // What a writer of the actor shows: whether it reaches the learner,
  // whether everything it wrote is acknowledged, whether it wrote anything.
  void SawWriter(Writer writer, bool reaches_learner, bool acknowledged,
                 bool wrote);

  // Whether `writer` is still watched: the learner was heard and the writer
  // has not yet shown that it works.
  bool Watching(Writer writer) const;
  // The learner heard so far (the participant its messages came from).
  std::optional<ParticipantId> learner() const;
  // The stream that stayed dark too long, in words, or nothing.
  std::optional<std::string> Stalled() const;

 private:
  struct WriterState {
    bool reached = false;  // seen matched with the learner
    bool healthy = false;  // and everything it wrote acknowledged
    std::optional<Clock::TimePoint> first_unacknowledged;
  };
  void HeardLearner(const ParticipantId& learner);
  std::optional<std::string> StalledWriter(const WriterState& state,
                                           const char* what,
                                           std::chrono::milliseconds ack_window,
                                           Clock::TimePoint now) const;

  const JoinHealthOptions options_;
  const Clock& clock_;
  mutable std::mutex mutex_;  // guards everything below
  std::optional<ParticipantId> learner_;
  std::optional<Clock::TimePoint> first_heard_;
  bool parameters_ = false, assignments_ = false, configuration_ = false;
  std::optional<Clock::TimePoint> waiting_for_configuration_since_;
  WriterState reports_, batches_;
};

}  // namespace remps

#endif  // REMPS_ACTOR_JOIN_HEALTH_H_
