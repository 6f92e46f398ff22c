// A role's stay in a run, for the roles that watch their own secured join
// (the actors, actor/join_health.h; the configurator): joins on a participant
// of its own, runs the role and, when the role says its join left a stream of
// the run dark (StalledJoin()), leaves and joins again on a new participant —
// a new handshake — up to `max_joins` participants in all. A secured
// participant that lost an endpoint's key material is healed this way instead
// of waiting out the learner's silence limit (docs/security.md). The last
// participant is not watched: whatever stalled four joins in a row is not the
// race of a handshake, and the run's own silence rules judge it, as without
// healing.
//
// Role needs Run(stop) -> Status, StalledJoin() and StopReason() ->
// optional<string>. The bus and the role are made by the caller's functions,
// so that tests can give it an in-process bus that loses a stream.
#ifndef REMPS_COMMON_TRANSPORT_REJOINING_SESSION_H_
#define REMPS_COMMON_TRANSPORT_REJOINING_SESSION_H_

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "common/base/status.h"
#include "common/transport/bus.h"

namespace remps {

inline constexpr int kMaxJoins = 5;

// Whether a role heals a stalled join: on a secured bus, unless
// REMPS_JOIN_HEAL=0 (the control of deploy/bench/secured_starts.sh).
inline bool JoinHealingWanted(bool secured) {
  const char* setting = std::getenv("REMPS_JOIN_HEAL");
  return secured && !(setting != nullptr && std::string_view(setting) == "0");
}

template <typename Role>
struct RejoiningSessionOptions {
  std::function<Result<std::unique_ptr<Bus>>()> connect;
  // Makes the role on the bus just connected (which outlives it); with
  // `watch_join`, one that watches its join.
  std::function<Result<std::unique_ptr<Role>>(Bus&, bool watch_join)> make_role;
  std::function<bool()> stop;
  int max_joins = kMaxJoins;
};

struct RejoiningSessionOutcome {
  // The role's StopReason(), or nothing when `stop` ended it.
  std::optional<std::string> stop_reason;
  int joins = 0;  // participants made (1: the first join worked)
};

// Fails with the first error of connect, make_role or the role's Run().
template <typename Role>
Result<RejoiningSessionOutcome> RunRejoiningSession(
    const RejoiningSessionOptions<Role>& options) {
  RejoiningSessionOutcome outcome;
  while (true) {
    REMPS_ASSIGN_OR_RETURN(std::unique_ptr<Bus> bus, options.connect());
    ++outcome.joins;
    const bool watch = outcome.joins < options.max_joins;
    REMPS_ASSIGN_OR_RETURN(std::unique_ptr<Role> role,
                           options.make_role(*bus, watch));
    REMPS_RETURN_IF_ERROR(role->Run(options.stop));
    const std::optional<std::string> stalled = role->StalledJoin();
    if (!stalled || options.stop()) {
      outcome.stop_reason = role->StopReason();
      return outcome;
    }
    spdlog::warn(
        "the join stalled ({}); leaving and joining again on a new "
        "participant ({} of {}{})",
        *stalled, outcome.joins + 1, options.max_joins,
        outcome.joins + 1 == options.max_joins ? ", the last, not watched"
                                               : "");
    // The role first: it holds the bus's endpoints.
    role.reset();
    bus.reset();
  }
}

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_REJOINING_SESSION_H_
