#include "common/transport/dds/conversions.h"

#include <algorithm>
#include <cmath>

namespace remps {

void ToWire(const BatchMessage& m, wire::TransitionBatch& out) {
  const TransitionColumns c = m.batch.columns();
  out.run_id(m.run_id);
  out.actor_id(m.actor_id);
  out.policy_version(m.policy_version);
  out.configuration_version(m.configuration_version);
  out.sequence_number(m.sequence_number);
  out.num_transitions(static_cast<uint32_t>(c.size));
  out.state_dim(static_cast<uint32_t>(m.batch.state_dim()));
  out.action_dim(static_cast<uint32_t>(m.batch.action_dim()));
  out.s().assign(c.states.begin(), c.states.end());
  out.a().assign(c.actions.begin(), c.actions.end());
  out.s_next().assign(c.next_states.begin(), c.next_states.end());
  out.reward().assign(c.rewards.begin(), c.rewards.end());
  out.done().assign(c.done.begin(), c.done.end());
  out.episode_id().assign(c.episode_ids.begin(), c.episode_ids.end());
  out.behaviour_log_prob().assign(c.log_probs.begin(), c.log_probs.end());
}

namespace {

Status CheckBatchShape(const wire::TransitionBatch& in) {
  const uint64_t n = in.num_transitions(), sd = in.state_dim(),
                 ad = in.action_dim();
  if (n == 0 || n > kMaxWireTransitions || sd == 0 || sd > kMaxWireDim ||
      ad == 0 || ad > kMaxWireDim) {
    return OutOfRangeError("batch header is absurd: " + std::to_string(n) +
                           " transitions of state dim " + std::to_string(sd) +
                           " and action dim " + std::to_string(ad));
  }
  if (in.s().size() != n * sd || in.s_next().size() != n * sd ||
      in.a().size() != n * ad || in.reward().size() != n ||
      in.done().size() != n || in.episode_id().size() != n ||
      in.behaviour_log_prob().size() != n) {
    return InvalidArgumentError("batch arrays do not match its header (" +
                                std::to_string(n) + " transitions)");
  }
  return OkStatus();
}

}  // namespace

Result<BatchMessage> FromWire(const wire::TransitionBatch& in) {
  wire::TransitionBatch copy = in;
  return FromWire(std::move(copy));
}

Result<BatchMessage> FromWire(wire::TransitionBatch&& in,
                              std::vector<uint64_t> episode_ids) {
  REMPS_RETURN_IF_ERROR(CheckBatchShape(in));
  // The wire's ids are unsigned long long, the batch's uint64_t: same width,
  // distinct types, so they are copied rather than moved.
  episode_ids.assign(in.episode_id().begin(), in.episode_id().end());
  std::optional<TransitionBatch> batch = TransitionBatch::FromColumns(
      static_cast<int>(in.state_dim()), static_cast<int>(in.action_dim()),
      {.states = std::move(in.s()),
       .actions = std::move(in.a()),
       .next_states = std::move(in.s_next()),
       .rewards = std::move(in.reward()),
       .log_probs = std::move(in.behaviour_log_prob()),
       .done = std::move(in.done()),
       .episode_ids = std::move(episode_ids)});
  REMPS_CHECK(batch.has_value());  // CheckBatchShape checked every length
  return BatchMessage{.run_id = in.run_id(),
                      .actor_id = in.actor_id(),
                      .policy_version = in.policy_version(),
                      .configuration_version = in.configuration_version(),
                      .sequence_number = in.sequence_number(),
                      .batch = std::move(*batch)};
}

void LendStorage(TransitionBatch::OwnedColumns& spare,
                 wire::TransitionBatch& sample) {
  sample.s() = std::move(spare.states);
  sample.a() = std::move(spare.actions);
  sample.s_next() = std::move(spare.next_states);
  sample.reward() = std::move(spare.rewards);
  sample.behaviour_log_prob() = std::move(spare.log_probs);
  sample.done() = std::move(spare.done);
}

void ToWire(const ParameterMessage& m, wire::ParameterUpdate& out) {
  out.run_id(m.run_id);
  out.version(m.version);
  out.theta(m.theta);
  out.run_ended(m.run_ended);
}

Result<ParameterMessage> FromWire(const wire::ParameterUpdate& in) {
  // The run's end carries no θ; every other update does.
  if ((in.theta().empty() && !in.run_ended()) ||
      in.theta().size() > (1u << 24)) {
    return InvalidArgumentError("parameter update has " +
                                std::to_string(in.theta().size()) + " values");
  }
  for (double t : in.theta()) {
    if (!std::isfinite(t))
      return InvalidArgumentError("parameter update is not finite");
  }
  return ParameterMessage{.run_id = in.run_id(),
                          .version = in.version(),
                          .theta = in.theta(),
                          .run_ended = in.run_ended()};
}

namespace {

wire::ConfigurationOutcome ToWireOutcome(ConfigurationMessage::Outcome status) {
  switch (status) {
    case ConfigurationMessage::Outcome::kProposed:
      return wire::CONFIGURATION_PROPOSED;
    case ConfigurationMessage::Outcome::kApplied:
      return wire::CONFIGURATION_APPLIED;
    case ConfigurationMessage::Outcome::kClipped:
      return wire::CONFIGURATION_APPLIED_CLIPPED;
    case ConfigurationMessage::Outcome::kRejected:
      return wire::CONFIGURATION_REJECTED;
  }
  return wire::CONFIGURATION_REJECTED;
}

Result<ConfigurationMessage::Outcome> FromWireOutcome(
    wire::ConfigurationOutcome status) {
  switch (status) {
    case wire::CONFIGURATION_PROPOSED:
      return ConfigurationMessage::Outcome::kProposed;
    case wire::CONFIGURATION_APPLIED:
      return ConfigurationMessage::Outcome::kApplied;
    case wire::CONFIGURATION_APPLIED_CLIPPED:
      return ConfigurationMessage::Outcome::kClipped;
    case wire::CONFIGURATION_REJECTED:
      return ConfigurationMessage::Outcome::kRejected;
  }
  return InvalidArgumentError("unknown configuration status on the wire");
}

template <typename Wire>
void ConfigurationToWire(const ConfigurationMessage& m, Wire& out) {
  out.run_id(m.run_id);
  out.version(m.version);
  out.omega(m.omega);
  out.outcome(ToWireOutcome(m.outcome));
  out.reason(m.reason);
}

template <typename Wire>
Result<ConfigurationMessage> ConfigurationFromWire(const Wire& in) {
  if (in.omega().size() > kMaxWireDim) {
    return InvalidArgumentError("configuration has " +
                                std::to_string(in.omega().size()) + " values");
  }
  REMPS_ASSIGN_OR_RETURN(const ConfigurationMessage::Outcome status,
                         FromWireOutcome(in.outcome()));
  return ConfigurationMessage{.run_id = in.run_id(),
                              .version = in.version(),
                              .omega = in.omega(),
                              .outcome = status,
                              .reason = in.reason()};
}

}  // namespace

void ToWire(const ConfigurationMessage& m, wire::ConfigurationProposal& out) {
  ConfigurationToWire(m, out);
}
void ToWire(const ConfigurationMessage& m, wire::AppliedConfiguration& out) {
  ConfigurationToWire(m, out);
}
Result<ConfigurationMessage> FromWire(const wire::ConfigurationProposal& in) {
  return ConfigurationFromWire(in);
}
Result<ConfigurationMessage> FromWire(const wire::AppliedConfiguration& in) {
  return ConfigurationFromWire(in);
}

void ToWire(const AssignmentMessage& m, wire::WorkAssignment& out) {
  out.run_id(m.run_id);
  out.actor_id(m.actor_id);
  out.iteration(m.iteration);
  out.policy_version(m.policy_version);
  out.configuration_version(m.configuration_version);
  out.sequence_number(m.sequence_number);
  out.episode_ids(m.episode_ids);
  out.dismissal(m.dismissed.has_value());
  out.grant(m.granted.has_value());
  out.addressee(m.dismissed ? *m.dismissed
                : m.granted ? *m.granted
                            : ParticipantId{});
}

Result<AssignmentMessage> FromWire(const wire::WorkAssignment& in) {
  if (in.dismissal() || in.grant()) {
    const char* what = in.dismissal() ? "a dismissal" : "an id grant";
    if (in.dismissal() && in.grant())
      return InvalidArgumentError("an assignment is a dismissal and a grant");
    if (!in.episode_ids().empty()) {
      return InvalidArgumentError(std::string(what) + " carries " +
                                  std::to_string(in.episode_ids().size()) +
                                  " episodes");
    }
    if (in.grant() && in.actor_id() == kUnassignedActorId)
      return InvalidArgumentError("an id grant of no id");
    AssignmentMessage m{.run_id = in.run_id(),
                        .actor_id = in.actor_id(),
                        .sequence_number = in.sequence_number()};
    (in.dismissal() ? m.dismissed : m.granted) = in.addressee();
    return m;
  }
  // A keepalive: addressed to no actor, for every actor to hear its learner.
  if (in.episode_ids().empty() && in.actor_id() == kUnassignedActorId) {
    return AssignmentMessage{.run_id = in.run_id(),
                             .actor_id = in.actor_id(),
                             .sequence_number = in.sequence_number()};
  }
  if (in.episode_ids().empty() ||
      in.episode_ids().size() > kMaxWireTransitions) {
    return InvalidArgumentError("work assignment has " +
                                std::to_string(in.episode_ids().size()) +
                                " episodes");
  }
  return AssignmentMessage{.run_id = in.run_id(),
                           .actor_id = in.actor_id(),
                           .iteration = in.iteration(),
                           .policy_version = in.policy_version(),
                           .configuration_version = in.configuration_version(),
                           .sequence_number = in.sequence_number(),
                           .episode_ids = in.episode_ids()};
}

void ToWire(const ProcessReport& m, wire::ProcessReport& out) {
  out.run_id(m.run_id);
  out.role(m.role == ProcessReport::Role::kActor     ? wire::ROLE_ACTOR
           : m.role == ProcessReport::Role::kLearner ? wire::ROLE_LEARNER
                                                     : wire::ROLE_CONFIGURATOR);
  out.process_id(m.process_id);
  out.iteration(m.iteration);
  out.policy_version(m.policy_version);
  out.configuration_version(m.configuration_version);
  out.transitions(m.transitions);
  out.episodes(m.episodes);
  out.transitions_per_second(m.transitions_per_second);
  out.idle_share(m.idle_share);
  out.collection_s(m.collection_s);
  out.optimisation_s(m.optimisation_s);
  out.projection_s(m.projection_s);
  out.publication_s(m.publication_s);
  out.live_actors(m.live_actors);
  out.late_batches(m.late_batches);
  out.rejected_batches(m.rejected_batches);
  out.run_ended(m.run_ended);
  out.message(m.message);
  out.completed_iterations(m.completed_iterations);
  out.rejected_by_kind(m.rejected_by_kind);
  out.return_mean(m.return_mean);
  out.reward_mean(m.reward_mean);
  out.j_exact(m.j_exact);
  out.eta(m.eta);
  out.kl(m.kl);
  out.ess(m.ess);
  out.primal(m.primal);
  out.waiting_for_configurator_s(m.waiting_for_configurator_s);
  out.applied(m.applied);
  out.clipped(m.clipped);
  out.rejected(m.rejected);
  out.awaiting_approval(m.awaiting_approval);
  out.omega(m.omega);
  out.workers(m.workers);
  out.steps_simulated(m.steps_simulated);
}

ProcessReport FromWire(const wire::ProcessReport& in) {
  return ProcessReport{
      .run_id = in.run_id(),
      .role = in.role() == wire::ROLE_ACTOR ? ProcessReport::Role::kActor
              : in.role() == wire::ROLE_LEARNER
                  ? ProcessReport::Role::kLearner
                  : ProcessReport::Role::kConfigurator,
      .process_id = in.process_id(),
      .iteration = in.iteration(),
      .policy_version = in.policy_version(),
      .configuration_version = in.configuration_version(),
      .transitions = in.transitions(),
      .episodes = in.episodes(),
      .transitions_per_second = in.transitions_per_second(),
      .idle_share = in.idle_share(),
      .collection_s = in.collection_s(),
      .optimisation_s = in.optimisation_s(),
      .projection_s = in.projection_s(),
      .publication_s = in.publication_s(),
      .live_actors = in.live_actors(),
      .late_batches = in.late_batches(),
      .rejected_batches = in.rejected_batches(),
      .run_ended = in.run_ended(),
      .message = in.message(),
      .completed_iterations = in.completed_iterations(),
      .rejected_by_kind = in.rejected_by_kind(),
      .return_mean = in.return_mean(),
      .reward_mean = in.reward_mean(),
      .j_exact = in.j_exact(),
      .eta = in.eta(),
      .kl = in.kl(),
      .ess = in.ess(),
      .primal = in.primal(),
      .waiting_for_configurator_s = in.waiting_for_configurator_s(),
      .applied = in.applied(),
      .clipped = in.clipped(),
      .rejected = in.rejected(),
      .awaiting_approval = in.awaiting_approval(),
      .omega = in.omega(),
      .workers = std::max<uint32_t>(in.workers(), 1),
      .steps_simulated = in.steps_simulated()};
}

}  // namespace remps
