// The transport-free view of the messages that cross process boundaries. Cores
// (actor, learner, configurator) see only these; the DDS adapter
// (common/transport/dds) converts them to and from the wire types of
// idl/remps_topics.idl.

#ifndef REMPS_COMMON_TRANSPORT_MESSAGES_H_
#define REMPS_COMMON_TRANSPORT_MESSAGES_H_

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/rollout/transition_batch.h"

namespace remps {

// A participant of the bus (one per process): the sender of a message, and
// what a publisher can tell it reaches.
using ParticipantId = std::array<uint8_t, 12>;

struct BatchMessage {
  std::string run_id;
  uint32_t actor_id = 0;
  uint64_t policy_version = 0;
  uint64_t configuration_version = 0;
  uint64_t sequence_number = 0;
  TransitionBatch batch{1, 1, 0};
};

struct ParameterMessage {
  std::string run_id;
  uint64_t version = 0;
  std::vector<double> theta;
  // The learner's last word on this topic (θ empty): the run is over. Actors
  // read it here rather than on the report topic, which would bring every
  // actor every other actor's heartbeat.
  bool run_ended = false;
};

// A proposed configuration ω of one version (iteration), or the
// configurator's decision on it: applied as proposed, applied clipped, or
// rejected (ω then is the configuration still in force).
struct ConfigurationMessage {
  enum class Outcome { kProposed, kApplied, kClipped, kRejected };
  std::string run_id;
  uint64_t version = 0;
  std::vector<double> omega;
  Outcome outcome = Outcome::kProposed;
  std::string reason;
};

// "proposed", "applied", "clipped" or "rejected": the word in
// configurations.csv and the logs.
std::string_view OutcomeName(ConfigurationMessage::Outcome outcome);

// The episodes one actor simulates for one iteration — or, with `dismissed`
// set and no episodes, a dismissal: the participant named there uses actor_id
// while another live process of the run holds it, and must exit.
struct AssignmentMessage {
  std::string run_id;
  uint32_t actor_id = 0;
  uint64_t iteration = 0;
  uint64_t policy_version = 0;
  uint64_t configuration_version = 0;
  uint64_t sequence_number = 0;
  std::vector<uint64_t> episode_ids;
  std::optional<ParticipantId> dismissed;
  // An id grant: `actor_id` is the id of this participant, an actor that
  // started without one (no episodes).
  std::optional<ParticipantId> granted;
};

// The id an actor started without one (--actor-id auto) reports under until
// the learner grants it one.
inline constexpr uint32_t kUnassignedActorId = 0xffffffffu;

// Whether actor `actor` needs `assignment`: work, a dismissal or a grant under
// its id, or a learner's keepalive (addressed to kUnassignedActorId, for every
// actor). An actor subscribes to these only (Bus::SubscribeAssignmentsTo), so
// that an assignment is delivered to one actor process, not to all of them.
inline bool AddressedTo(const AssignmentMessage& assignment, uint32_t actor) {
  return assignment.actor_id == actor ||
         assignment.actor_id == kUnassignedActorId;
}

// How an actor's report.message starts while its last assignment failed (the
// reason follows; report.iteration is that assignment's iteration).
inline constexpr char kActorFailurePrefix[] = "failed: ";

// What one batch may carry between processes (no honest sender exceeds it;
// a receiver rejects more unread): observations and actions of at most
// kMaxWireDim numbers, at most kMaxWireTransitions transitions.
inline constexpr uint32_t kMaxWireDim = 4096;
inline constexpr uint32_t kMaxWireTransitions = 1u << 22;

// The most rollout workers one actor process runs (a bound on threads, not a
// recommendation: a process needs no more workers than its host has
// simulators to wait on or cores to compute on).
inline constexpr int kMaxActorWorkers = 4096;

// What a process says about itself, periodically (its heartbeat): actors
// "ready for work at this version" and their rates, the learner its iteration's
// time split, the configurator its last decision.
struct ProcessReport {
  enum class Role { kActor, kLearner, kConfigurator };
  std::string run_id;
  Role role = Role::kActor;
  uint32_t process_id = 0;
  uint64_t iteration = 0;
  uint64_t policy_version = 0;
  uint64_t configuration_version = 0;
  uint64_t transitions = 0;
  uint64_t episodes = 0;
  double transitions_per_second = 0;
  double idle_share = 0;  // fraction of wall time spent waiting
  // Learner only: the time split of the last iteration and its transport
  // stats.
  double collection_s = 0, optimisation_s = 0, projection_s = 0,
         publication_s = 0;
  uint32_t live_actors = 0;
  // Over the run: batches of work finished after its iteration closed
  // (expected, unused), and batches rejected (docs/wire_format.md).
  uint64_t late_batches = 0, rejected_batches = 0;
  // Learner only: the run is over (finished or failed, `message` says which);
  // every role of the run exits when it hears this.
  bool run_ended = false;
  std::string message;
  // Learner only: iterations completed (the last one is iteration
  // completed_iterations − 1, whose figures this report carries); 0 before
  // the first.
  uint64_t completed_iterations = 0;
  // Learner only: rejected batches over the run per kind, indexed in the
  // order of BatchRejection (common/transport/batch_validation.h).
  std::vector<uint64_t> rejected_by_kind;
  // Learner only: the learning curve at the last iteration (NaN where not
  // known: j_exact without an exact model, η and KL for methods without a
  // dual), and how long it has been waiting for the configurator's decision
  // on the current proposal (0 when not waiting).
  double return_mean = kUnknown, reward_mean = kUnknown, j_exact = kUnknown,
         eta = kUnknown, kl = kUnknown, ess = kUnknown, primal = kUnknown;
  double waiting_for_configurator_s = 0;
  // Configurator only: its decisions over the run by outcome, whether one
  // waits for an operator's approval, and the ω in force.
  uint64_t applied = 0, clipped = 0, rejected = 0;
  bool awaiting_approval = false;
  std::vector<double> omega;
  // Actor only: its rollout workers, each running one assignment at a time
  // (0 from a process that predates them: read as 1).
  uint32_t workers = 1;
  // Actor only: steps simulated so far, those of assignments still running
  // included. It rises while a slow simulator works; it stands still when one
  // is stuck.
  uint64_t steps_simulated = 0;

  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_MESSAGES_H_
