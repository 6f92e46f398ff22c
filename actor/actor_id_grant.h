// An actor started without an id (--actor-id auto) asks the run's learner for
// one: it reports under kUnassignedActorId until the learner's grant for its
// participant arrives on the assignments topic. The learner hands out the
// lowest id no participant of the run has used, so one actor command line
// serves every host. Transport-free: any Bus.

#ifndef REMPS_ACTOR_ACTOR_ID_GRANT_H_
#define REMPS_ACTOR_ACTOR_ID_GRANT_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "common/base/status.h"
#include "common/transport/bus.h"

namespace remps {

struct IdRequestOptions {
  std::string run_id;
  // How long to ask before giving up (the learner may not be up yet).
  std::chrono::milliseconds timeout{60'000};
  std::chrono::milliseconds ask_every{200};
  std::function<bool()> cancelled = [] { return false; };
};

// The granted id; kDeadlineExceeded naming the run when no grant came within
// the timeout, kUnavailable when `cancelled` said so.
Result<uint32_t> RequestActorId(Bus& bus, const IdRequestOptions& options);

}  // namespace remps

#endif  // REMPS_ACTOR_ACTOR_ID_GRANT_H_
