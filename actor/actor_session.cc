#include "actor/actor_session.h"

#include <spdlog/spdlog.h>

namespace remps {

Result<ActorSessionOutcome> RunActorSession(
    const ActorSessionOptions& options) {
  ActorSessionOutcome outcome;
  while (true) {
    REMPS_ASSIGN_OR_RETURN(std::unique_ptr<Bus> bus, options.connect());
    ++outcome.joins;
    const bool watch = outcome.joins < options.max_joins;
    REMPS_ASSIGN_OR_RETURN(std::unique_ptr<ActorRole> role,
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
