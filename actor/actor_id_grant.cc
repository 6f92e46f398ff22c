#include "actor/actor_id_grant.h"

namespace remps {

Result<uint32_t> RequestActorId(Bus& bus, const IdRequestOptions& options) {
  REMPS_ASSIGN_OR_RETURN(auto assignments, bus.SubscribeAssignments());
  REMPS_ASSIGN_OR_RETURN(auto reports, bus.PublishReports());
  const ParticipantId self = bus.id();
  const ProcessReport request{.run_id = options.run_id,
                              .role = ProcessReport::Role::kActor,
                              .process_id = kUnassignedActorId};
  const auto deadline = std::chrono::steady_clock::now() + options.timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (options.cancelled())
      return MakeError(ErrorCode::kUnavailable,
                       "shutting down while asking for an actor id");
    // Asking is a report; one lost is asked again.
    (void)reports->Publish(request);
    const auto next_ask = std::chrono::steady_clock::now() + options.ask_every;
    while (std::chrono::steady_clock::now() < next_ask) {
      assignments->WaitForData(options.ask_every);
      while (auto delivery = assignments->Take()) {
        const auto& message = delivery->message;
        if (message && message->run_id == options.run_id &&
            message->granted == self) {
          return message->actor_id;
        }
      }
    }
  }
  return MakeError(
      ErrorCode::kDeadlineExceeded,
      "no learner of run " + options.run_id + " was heard of in " +
          std::to_string(
              std::chrono::duration_cast<std::chrono::seconds>(options.timeout)
                  .count()) +
          " s while this actor asked for an id (is the run id right? is the "
          "learner up?)");
}

}  // namespace remps
