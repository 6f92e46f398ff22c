// An actor's stay in a run: joins on a participant of its own, runs the role
// and, when the role says its join left a stream of the run dark
// (ActorRole::StalledJoin, join_health.h), leaves and joins again on a new
// participant — a new handshake — up to `max_joins` participants in all. A
// secured participant that lost an endpoint's key material is healed this way
// instead of waiting out the learner's silence limit. The last participant is
// not watched: whatever stalled three or four joins in a row is not the race
// of a handshake, and the run's own silence rules judge it, as without
// healing.
//
// The bus and the role are made by the caller's functions, so that tests can
// give it an in-process bus that loses a stream.
#ifndef REMPS_ACTOR_ACTOR_SESSION_H_
#define REMPS_ACTOR_ACTOR_SESSION_H_

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "actor/actor_role.h"
#include "common/base/status.h"
#include "common/transport/bus.h"

namespace remps {

struct ActorSessionOptions {
  std::function<Result<std::unique_ptr<Bus>>()> connect;
  // Makes the role on the bus just connected (which outlives it); with
  // `watch_join`, one that watches its join (ActorRoleOptions::join_health).
  std::function<Result<std::unique_ptr<ActorRole>>(Bus&, bool watch_join)>
      make_role;
  std::function<bool()> stop;
  int max_joins = 5;
};

struct ActorSessionOutcome {
  // The role's StopReason(), or nothing when `stop` ended it.
  std::optional<std::string> stop_reason;
  int joins = 0;  // participants made (1: the first join worked)
};

// Fails with the first error of connect, make_role or the role's Run().
Result<ActorSessionOutcome> RunActorSession(const ActorSessionOptions& options);

}  // namespace remps

#endif  // REMPS_ACTOR_ACTOR_SESSION_H_
