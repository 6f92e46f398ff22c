// An actor's stay in a run: joins on a participant of its own, runs the role
// and, when the role says its join left a stream of the run dark
// (ActorRole::StalledJoin, join_health.h), leaves and joins again on a new
// participant — a new handshake — up to `max_joins` participants in all. A
// secured participant that lost an endpoint's key material is healed this way
// instead of waiting out the learner's silence limit.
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
  // Makes the role on the bus just connected (which outlives it).
  std::function<Result<std::unique_ptr<ActorRole>>(Bus&)> make_role;
  std::function<bool()> stop;
  int max_joins = 5;
};

struct ActorSessionOutcome {
  // The role's StopReason(), or nothing when `stop` ended it.
  std::optional<std::string> stop_reason;
  int joins = 0;  // participants made (1: the first join worked)
};

// Fails with the first error of connect, make_role or the role's Run(), and
// when the join stalls on the last participant allowed (naming the stream).
Result<ActorSessionOutcome> RunActorSession(const ActorSessionOptions& options);

}  // namespace remps

#endif  // REMPS_ACTOR_ACTOR_SESSION_H_
