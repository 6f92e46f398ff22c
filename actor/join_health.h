// Whether an actor's participant joined its run completely. Fast DDS 2.9's
// secured handshake now and then loses the key material of an endpoint when
// participants join at once (docs/security.md, "Known limitations"): that
// endpoint's messages never arrive while other endpoints' do. Seen from the
// actor, a stream of the run stays dark:
//   - work addressed to this actor arrives but the parameters it needs never
//     do (the learner publishes them before any work), or the parameters
//     arrive but no assignment or keepalive ever does;
//   - an assignment waits for a configuration that never arrives;
//   - the learner never matches one of the actor's writers (reports,
//     batches), or never acknowledges what it wrote;
//   - before anything of the learner arrives, a reader is matched with the
//     actor's reports and never acknowledges them (a learner that cannot
//     decode them waits for this actor and sends it nothing);
//   - secured messages that this participant cannot decode keep arriving
//     (Bus::undecodable_messages rising without a pause of `undecodable_gap`)
//     while a stream of the learner has not worked yet: the case where
//     nothing of the learner gets through at all.
// Stalled() names the dark stream once it has been dark for `window` (an
// assignment after the parameters: `window` plus the learner's keepalive
// period, the longest a healthy learner is silent on them; batch
// acknowledgments: twice `window`, for a learner that is slow to read). A
// learner that waits for its configurator publishes keepalives and nothing
// else, which is no stall. Only the start is checked: a stream that worked
// once is not checked again. The cure is a new participant: a new handshake
// (common/transport/rejoining_session.h).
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
#include "common/transport/undecodable_streak.h"

namespace remps {

struct JoinHealthOptions {
  std::chrono::milliseconds window = kJoinWindow;
  std::chrono::milliseconds keepalive_period{5000};  // the learner's default
  std::chrono::milliseconds undecodable_gap = kUndecodableGap;
};

class JoinHealth {
 public:
  enum class Writer { kReports, kBatches };

  JoinHealth(const JoinHealthOptions& options, const Clock& clock)
      : options_(options), clock_(clock) {}

  // Something of the learner arrived, from participant `learner`: its
  // parameters, or an assignment (`work`: addressed to this actor; else a
  // keepalive or a word to another actor).
  void HeardParameters(const ParticipantId& learner);
  void HeardAssignment(const ParticipantId& learner, bool work);
  void HeardConfiguration();
  // Whether an assignment is held back because no configuration arrived.
  void WaitingForConfiguration(bool waiting);
  // What a writer of the actor shows: whether it reaches the learner,
  // whether everything it wrote is acknowledged, whether it wrote anything.
  void SawWriter(Writer writer, bool reaches_learner, bool acknowledged,
                 bool wrote);
  // The bus's count of messages it could not decode, so far.
  void SawUndecodable(uint64_t total);
  // Before the learner is heard: whether the report writer is matched with
  // any reader, and whether all it wrote is acknowledged. Reports that a
  // matched reader never acknowledges are a learner that cannot read this
  // actor (and waits for it, sending nothing).
  void SawReportsUnheard(bool matched, bool acknowledged);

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
  std::optional<Clock::TimePoint> first_work_;
  UndecodableStreak undecodable_{options_.undecodable_gap};
  std::optional<Clock::TimePoint> reports_unacknowledged_since_;
  std::optional<Clock::TimePoint> waiting_for_configuration_since_;
  WriterState reports_, batches_;
};

}  // namespace remps

#endif  // REMPS_ACTOR_JOIN_HEALTH_H_
