#include "learner/sampling/distributed_sampler.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>
#include <set>

namespace remps {
namespace {

using namespace std::chrono_literals;

// Transitions per assignment the learner aims for: large enough to amortise a
// message, small enough to spread an iteration over every actor — and a batch
// within half of the shared-memory profile's 1 MiB message
// (deploy/dds/profiles.xml), header and encapsulation included.
constexpr size_t kTransitionsPerAssignment = 8000;
constexpr size_t kMaxBatchBytes = 512 * 1024;
// Per actor: one running on each of its workers and three queued behind them,
// so that a worker never waits for the learner's next assignment.
constexpr int kAssignmentsQueuedPerActor = 3;
constexpr size_t kMaxEpisodesPerAssignment = 4096;

}  // namespace

uint64_t BatchAccounting::rejected_total() const {
  uint64_t total = 0;
  for (const auto& [kind, count] : rejected) total += count;
  return total;
}

// What one iteration's collection has seen and asked for so far.
struct DistributedSampler::Iteration {
  uint64_t number = 0;
  std::vector<double> theta, omega;
  TransitionBatch* out = nullptr;
  size_t budget = 0;
  BatchExpectation expected;
  AssignmentSizing sizing;
  AssignmentRounds rounds;  // how the new episodes are handed out
  EpisodeLedger ledger;
  std::vector<BatchMessage> messages;  // accepted batches, in arrival order
  std::deque<uint64_t> redo;           // episodes of silent actors
  std::map<uint64_t, Clock::TimePoint> sent_at;  // by assignment sequence
  uint64_t next_episode = 0;
  uint64_t assembled = 0;  // episodes copied into `out`
  bool proposed = false;   // ω of this iteration went to the configurator
  std::vector<double> applied_omega;
  Clock::TimePoint publication_start, collection_start, last_progress;
  Clock::TimePoint last_waiting_report, last_waiting_warning;
};

Status CheckTransitionsFitTheWire(const EnvSpec& spec) {
  const int observation = spec.observation_space.dim();
  const int action = spec.action_space.dim();
  if (observation <= static_cast<int>(kMaxWireDim) &&
      action <= static_cast<int>(kMaxWireDim)) {
    return OkStatus();
  }
  return InvalidArgumentError(
      "environment '" + spec.name + "' has " + std::to_string(observation) +
      "-dimensional observations and " + std::to_string(action) +
      "-dimensional actions; batches between processes carry at most " +
      std::to_string(kMaxWireDim) +
      " numbers each: run it in-process (--actors 0) or make its "
      "observations smaller");
}

Result<std::unique_ptr<DistributedSampler>> DistributedSampler::Create(
    Bus& bus, const DistributedSamplerOptions& options, const EnvSpec& spec,
    const Clock& clock) {
  REMPS_RETURN_IF_ERROR(CheckTransitionsFitTheWire(spec));
  auto sampler = std::unique_ptr<DistributedSampler>(
      new DistributedSampler(options, spec, clock));
  REMPS_ASSIGN_OR_RETURN(sampler->parameters_, bus.PublishParameters());
  REMPS_ASSIGN_OR_RETURN(sampler->proposals_, bus.PublishProposals());
  REMPS_ASSIGN_OR_RETURN(sampler->decisions_, bus.SubscribeConfigurations());
  REMPS_ASSIGN_OR_RETURN(sampler->assignments_, bus.PublishAssignments());
  REMPS_ASSIGN_OR_RETURN(sampler->batches_, bus.SubscribeBatches());
  REMPS_ASSIGN_OR_RETURN(sampler->reports_, bus.SubscribeReports());
  REMPS_ASSIGN_OR_RETURN(sampler->own_reports_, bus.PublishReports());
  return sampler;
}

DistributedSampler::DistributedSampler(const DistributedSamplerOptions& options,
                                       EnvSpec spec, const Clock& clock)
    : options_(options),
      spec_(std::move(spec)),
      clock_(clock),
      accounting_(*options_.accounting) {}

DistributedSampler::~DistributedSampler() = default;

Result<SampleStats> DistributedSampler::Collect(std::span<const double> theta,
                                                std::span<const double> omega,
                                                uint64_t iteration,
                                                TransitionBatch& out) {
  Begin(theta, omega, iteration, out);
  while (true) {
    REMPS_ASSIGN_OR_RETURN(const bool complete, Advance());
    if (complete) break;
    WaitForTraffic();
  }
  return Finish();
}

void DistributedSampler::Begin(std::span<const double> theta,
                               std::span<const double> omega,
                               uint64_t iteration, TransitionBatch& out) {
  it_ = std::make_unique<Iteration>();
  Iteration& it = *it_;
  it.number = iteration;
  it.theta.assign(theta.begin(), theta.end());
  it.omega.assign(omega.begin(), omega.end());
  it.out = &out;
  it.budget = out.capacity();
  it.sizing = {.target_transitions = TransitionsPerAssignment(
                   spec_.observation_space.dim(), spec_.action_space.dim(),
                   kMaxBatchBytes, kTransitionsPerAssignment),
               .max_episodes = kMaxEpisodesPerAssignment};
  const size_t max_steps =
      static_cast<size_t>(std::max(spec_.max_episode_steps, 1));
  it.expected = {.run_id = options_.run_id,
                 .policy_version = iteration,
                 .configuration_version = iteration,
                 .max_transitions = it.sizing.max_episodes * max_steps,
                 .spec = &spec_};
  // The sample set grows as the prefix of received episodes does, so that
  // little copying is left once the last batch is in.
  out.Clear();
  phase_ = actors_joined_ ? Phase::kAwaitingDecision : Phase::kAwaitingActors;
}

Result<bool> DistributedSampler::Advance() {
  if (options_.cancelled())
    return MakeError(ErrorCode::kUnavailable, "shutting down");
  const auto now = clock_.Now();
  switch (phase_) {
    case Phase::kAwaitingActors:
      REMPS_RETURN_IF_ERROR(AwaitActors(now));
      if (phase_ == Phase::kAwaitingActors) return false;
      [[fallthrough]];
    case Phase::kAwaitingDecision:
      TakeReports(now);
      return AwaitDecision(now);
    case Phase::kCollecting:
      return CollectPass(now);
  }
  return false;
}

Status DistributedSampler::AwaitActors(Clock::TimePoint now) {
  if (!actors_deadline_) {
    actors_deadline_ = now + options_.progress_timeout;
    awaiting_actors_since_ = now;
  }
  TakeReports(now);
  // Actors hear of the learner while it waits for them, and so can tell a
  // learner that does not read them (a secured join that lost key material,
  // actor/join_health.h) from one that waits for others.
  KeepActorsHearing(now);
  const uint32_t live = TransportStatsAt(now).live_actors;
  // Roles that wait for a learner hear of it while it waits for them.
  if (!last_waiting_report_ ||
      now - *last_waiting_report_ > options_.waiting_report_period) {
    PublishReport(WaitingReport("waiting for actors (" + std::to_string(live) +
                                " of " + std::to_string(options_.min_actors) +
                                ")"));
    last_waiting_report_ = now;
  }
  if (live < options_.min_actors) {
    if (now <= *actors_deadline_) return OkStatus();
    // Better a run with fewer actors than none: the results do not depend
    // on how many there are.
    if (live == 0) {
      return MakeError(ErrorCode::kDeadlineExceeded,
                       "no actor joined within " +
                           std::to_string(options_.progress_timeout.count()) +
                           " ms");
    }
    spdlog::warn("only {} of {} actors joined within {} ms; starting with them",
                 live, options_.min_actors, options_.progress_timeout.count());
  }
  actors_joined_ = true;
  phase_ = Phase::kAwaitingDecision;
  if (live > 0) {
    spdlog::info("{} actors with {} rollout workers joined in {:.2f} s", live,
                 LiveWorkers(now), Seconds(now - *awaiting_actors_since_));
  }
  return OkStatus();
}

Status DistributedSampler::Propose(Clock::TimePoint now) {
  Iteration& it = *it_;
  it.proposed = true;
  it.publication_start = it.last_waiting_report = it.last_waiting_warning = now;
  return PublishWithRetry(*proposals_,
                          ConfigurationMessage{.run_id = options_.run_id,
                                               .version = it.number,
                                               .omega = it.omega,
                                               .reason = "learner"},
                          "the proposal of omega", options_.cancelled);
}

Result<bool> DistributedSampler::AwaitDecision(Clock::TimePoint now) {
  Iteration& it = *it_;
  if (!it.proposed) REMPS_RETURN_IF_ERROR(Propose(now));
  KeepActorsHearing(now);
  if (now - it.last_waiting_report > options_.waiting_report_period) {
    ProcessReport report =
        WaitingReport("iteration " + std::to_string(it.number) +
                      ": waiting for the configurator to apply omega");
    report.waiting_for_configurator_s = Seconds(now - it.publication_start);
    PublishReport(report);
    it.last_waiting_report = now;
  }
  if (now - it.last_waiting_warning > options_.waiting_warning_period) {
    spdlog::warn(
        "iteration {}: still no applied configuration after {:.0f} s (is "
        "remps-configurator running? does it wait for `remps approve`?)",
        it.number, Seconds(now - it.publication_start));
    it.last_waiting_warning = now;
  }
  // No deadline: a configurator that is down, or an operator deciding on a
  // manual approval, holds the run, but never ends it.
  while (auto delivery = decisions_->Take()) {
    auto& decision = delivery->message;
    if (!decision || decision->run_id != options_.run_id ||
        decision->version != it.number)
      continue;
    if (decision->outcome == ConfigurationMessage::Outcome::kRejected) {
      return FailedPreconditionError(
          "the configurator rejected omega of iteration " +
          std::to_string(it.number) + ": " + decision->reason);
    }
    if (decision->omega.size() != it.omega.size()) {
      return FailedPreconditionError(
          "the configurator applied an omega of the wrong size in "
          "iteration " +
          std::to_string(it.number));
    }
    if (decision->outcome == ConfigurationMessage::Outcome::kClipped) {
      spdlog::info("iteration {}: the configurator clipped omega ({})",
                   it.number, decision->reason);
    }
    it.applied_omega = std::move(decision->omega);
    REMPS_RETURN_IF_ERROR(StartCollection(now));
    return CollectPass(clock_.Now());
  }
  return false;
}

Status DistributedSampler::StartCollection(Clock::TimePoint now) {
  REMPS_RETURN_IF_ERROR(
      PublishWithRetry(*parameters_,
                       ParameterMessage{.run_id = options_.run_id,
                                        .version = it_->number,
                                        .theta = it_->theta},
                       "the parameters", options_.cancelled));
  phase_ = Phase::kCollecting;
  it_->collection_start = it_->last_progress = now;
  return OkStatus();
}

Result<bool> DistributedSampler::CollectPass(Clock::TimePoint now) {
  Iteration& it = *it_;
  if (Complete()) return true;
  // A restarted actor never got its old process's assignments.
  for (const uint32_t actor : TakeReports(now)) RedoWorkOf(actor, "restarted");
  TakeBatches(now);
  AssembleReceivedPrefix();
  ReassignLostAssignments(now);
  ReassignSilentActors(now);
  if (const auto failure = EveryLiveActorFailed(now)) {
    return MakeError(ErrorCode::kFailedPrecondition,
                     "every actor failed its work in iteration " +
                         std::to_string(it.number) + "; " + *failure);
  }
  REMPS_RETURN_IF_ERROR(AssignWork(now));
  if (Complete()) return true;
  KeepActorsHearing(now);
  if (now - it.last_waiting_report > options_.waiting_report_period) {
    // The configurator and the monitor hear the learner during a long
    // collection too.
    PublishReport(WaitingReport(
        "iteration " + std::to_string(it.number) + ": collecting, " +
        std::to_string(it.ledger.prefix_transitions()) + " of " +
        std::to_string(it.budget) + " transitions"));
    it.last_waiting_report = now;
  }
  if (now - it.last_progress > options_.progress_timeout) {
    const auto failure = AnActorsFailure();
    return MakeError(ErrorCode::kDeadlineExceeded,
                     "no batches and no steps for " +
                         std::to_string(options_.progress_timeout.count()) +
                         " ms in iteration " + std::to_string(it.number) +
                         " (" + std::to_string(last_seen_.size()) +
                         " actors seen)" +
                         (failure ? "; " + *failure : std::string()));
  }
  return false;
}

std::optional<std::string> DistributedSampler::FailureOf(uint32_t actor) const {
  const auto report = actor_report_.find(actor);
  if (report == actor_report_.end() ||
      !report->second.message.starts_with(kActorFailurePrefix)) {
    return std::nullopt;
  }
  return "actor " + std::to_string(actor) + ": " +
         report->second.message.substr(std::strlen(kActorFailurePrefix));
}

std::optional<std::string> DistributedSampler::EveryLiveActorFailed(
    Clock::TimePoint now) const {
  std::optional<std::string> first;
  for (const auto& [actor, report] : actor_report_) {
    if (!Live(actor, now)) continue;
    const auto failure = FailureOf(actor);
    if (!failure || report.iteration != it_->number) return std::nullopt;
    if (!first) first = failure;
  }
  return first;
}

std::optional<std::string> DistributedSampler::AnActorsFailure() const {
  for (const auto& [actor, report] : actor_report_) {
    if (auto failure = FailureOf(actor)) return failure;
  }
  return std::nullopt;
}

void DistributedSampler::WaitForTraffic() {
  switch (phase_) {
    case Phase::kAwaitingActors:
      reports_->WaitForData(100ms);
      return;
    case Phase::kAwaitingDecision:
      decisions_->WaitForData(100ms);
      return;
    case Phase::kCollecting:
      batches_->WaitForData(10ms);
      return;
  }
}

Result<SampleStats> DistributedSampler::Finish() {
  Iteration& it = *it_;
  TransitionBatch& out = *it.out;
  AssembleReceivedPrefix();
  if (out.full() && out.done(out.size() - 1) == DoneFlag::kRunning)
    out.MarkLastAsBudgetCut();
  // The batches' memory carries the next iteration's batches.
  for (BatchMessage& message : it.messages)
    batches_->Recycle(std::move(message));
  const auto end = clock_.Now();
  const CollectionProgress progress = Progress(end);
  episode_length_estimate_ = EstimatedEpisodeLength(progress);
  SampleStats stats = ComputeSampleStats(out);
  stats.transport = TransportStatsAt(end);
  stats.applied_omega = std::move(it.applied_omega);
  stats.transport->publication_s =
      Seconds(it.collection_start - it.publication_start);
  const double collection_s = Seconds(end - it.collection_start);
  ingested_ += progress.received_transitions;
  stats.transport->ingest_per_second =
      collection_s > 0 ? progress.received_transitions / collection_s : 0;
  it_.reset();
  return stats;
}

void DistributedSampler::AssembleReceivedPrefix() {
  Iteration& it = *it_;
  TransitionBatch& out = *it.out;
  for (; it.assembled < it.ledger.prefix_episodes() && !out.full();
       ++it.assembled) {
    const EpisodeLedger::Slice& slice = it.ledger.slice(it.assembled);
    out.AppendRange(it.messages[slice.message].batch, slice.begin,
                    std::min(slice.length, out.capacity() - out.size()));
  }
}

void DistributedSampler::CountUnused(BatchRejection kind,
                                     const BatchMessage* message,
                                     const ParticipantId& sender,
                                     const std::string& why) {
  // Work of a finished iteration from the actor it was assigned to is
  // routine: the last assignments still running when the budget was complete.
  if (kind == BatchRejection::kStaleVersion && message != nullptr) {
    const auto owner = participant_of_.find(message->actor_id);
    if (owner != participant_of_.end() && owner->second == sender) {
      ++accounting_.late;
      return;
    }
  }
  // Logged once per kind.
  if (accounting_.rejected[kind]++ == 0)
    spdlog::warn("rejected a batch ({}): {}", BatchRejectionName(kind), why);
}

BatchVerdict DistributedSampler::Judge(const BatchMessage& message,
                                       const ParticipantId& sender) const {
  BatchVerdict verdict = ValidateBatch(message, it_->expected, last_sequence_);
  // Actor ids are the run's: another run's actor is not an impersonator. Of
  // this run, the sender comes before anything else — a second process under
  // an id restarts its sequence numbers, and would otherwise be taken for an
  // actor repeating itself.
  const auto owner = participant_of_.find(message.actor_id);
  const bool of_this_run =
      verdict.accepted || verdict.rejection != BatchRejection::kUnknownRun;
  if (of_this_run && !ProvenActor(sender, message.actor_id)) {
    return {.accepted = false,
            .rejection = BatchRejection::kImpersonation,
            .reason = "a participant authenticated as " +
                      AuthenticatedAs(sender) + " sent a batch as actor " +
                      std::to_string(message.actor_id)};
  }
  if (of_this_run && owner != participant_of_.end() &&
      owner->second != sender) {
    return {.accepted = false,
            .rejection = BatchRejection::kImpersonation,
            .reason = "actor id " + std::to_string(message.actor_id) +
                      " is already used by another participant"};
  }
  // Only episodes assigned to this actor may enter: a well-formed batch from a
  // participant that was not asked would otherwise be taken as data.
  for (size_t i = 0; verdict.accepted && i < message.batch.size(); ++i) {
    const uint64_t episode = message.batch.episode_id(i);
    if (!it_->ledger.IsAssignedTo(episode, message.actor_id)) {
      verdict = {.accepted = false,
                 .rejection = BatchRejection::kUnassigned,
                 .reason = "actor " + std::to_string(message.actor_id) +
                           " sent episode " + std::to_string(episode) +
                           ", which it was not assigned"};
    }
  }
  return verdict;
}

bool DistributedSampler::ProvenActor(const ParticipantId& sender,
                                     uint32_t actor) const {
  return !options_.authenticated_actor ||
         options_.authenticated_actor(sender) == actor;
}

std::string DistributedSampler::AuthenticatedAs(
    const ParticipantId& sender) const {
  const auto proven = options_.authenticated_actor(sender);
  return proven ? "actor " + std::to_string(*proven) : "no actor";
}

void DistributedSampler::TakeBatches(Clock::TimePoint now) {
  while (auto delivery = batches_->Take()) {
    if (!delivery->message) {
      const Error& error = delivery->message.error();
      CountUnused(error.code() == ErrorCode::kOutOfRange
                      ? BatchRejection::kAbsurdSize
                      : BatchRejection::kWrongDimensions,
                  nullptr, delivery->sender, error.message());
      continue;
    }
    const BatchVerdict verdict = Judge(*delivery->message, delivery->sender);
    if (!verdict.accepted) {
      CountUnused(verdict.rejection, &*delivery->message, delivery->sender,
                  verdict.reason);
      continue;
    }
    Accept(std::move(*delivery->message), delivery->sender, now);
  }
}

void DistributedSampler::Accept(BatchMessage message,
                                const ParticipantId& sender,
                                Clock::TimePoint now) {
  Iteration& it = *it_;
  last_sequence_[message.actor_id] = message.sequence_number;
  participant_of_.emplace(message.actor_id, sender);
  last_seen_[message.actor_id] = now;
  it.last_progress = now;
  const TransitionBatch& b = message.batch;
  for (size_t i = 0; i < b.size();) {
    size_t j = i;
    while (j < b.size() && b.episode_id(j) == b.episode_id(i)) ++j;
    it.ledger.Receive(
        b.episode_id(i),
        {.message = it.messages.size(), .begin = i, .length = j - i});
    i = j;
  }
  it.messages.push_back(std::move(message));
}

void DistributedSampler::ReassignLostAssignments(Clock::TimePoint now) {
  Iteration& it = *it_;
  for (const auto& [sequence, actor] : it.ledger.Outstanding()) {
    const auto report = actor_report_.find(actor);
    const auto deadline = AssignmentDeadline(
        static_cast<size_t>(it.ledger.InFlight(actor)),
        it.sizing.target_transitions,
        report == actor_report_.end() ? 0
                                      : report->second.transitions_per_second,
        options_.assignment_timeout);
    if (now - it.sent_at[sequence] <= deadline) continue;
    // Slow is not lost: an actor whose simulators still step is working
    // through what it holds (a remote simulator, tens of milliseconds a
    // step). Its assignments go to others once it stands still.
    if (Stepping(actor, now)) continue;
    const std::vector<uint64_t> missing =
        it.ledger.WithdrawAssignment(sequence);
    it.redo.insert(it.redo.end(), missing.begin(), missing.end());
    spdlog::warn(
        "assignment {} to actor {} had no answer for {:.1f} s; its {} "
        "episodes go to the others",
        sequence, actor, Seconds(now - it.sent_at[sequence]), missing.size());
  }
}

void DistributedSampler::ReassignSilentActors(Clock::TimePoint now) {
  for (const uint32_t actor : it_->ledger.ActorsWithWork()) {
    if (Live(actor, now)) continue;
    const auto seen = last_seen_.find(actor);
    RedoWorkOf(actor, fmt::format("silent for {:.2f} s",
                                  seen == last_seen_.end()
                                      ? 0.0
                                      : Seconds(now - seen->second)));
  }
}

void DistributedSampler::RedoWorkOf(uint32_t actor, const std::string& why) {
  const std::vector<uint64_t> missing = it_->ledger.Withdraw(actor);
  if (missing.empty()) return;
  it_->redo.insert(it_->redo.end(), missing.begin(), missing.end());
  spdlog::warn("actor {} {}; its {} episodes go to the others", actor, why,
               missing.size());
}

bool DistributedSampler::Live(uint32_t actor, Clock::TimePoint now) const {
  const auto seen = last_seen_.find(actor);
  return seen != last_seen_.end() &&
         now - seen->second <= options_.actor_timeout;
}

CollectionProgress DistributedSampler::Progress(Clock::TimePoint now) const {
  const Iteration& it = *it_;
  CollectionProgress progress{
      .budget = it.budget,
      .received_transitions = it.ledger.received_transitions(),
      .received_episodes = it.ledger.received_episodes(),
      .pending_episodes = it.ledger.pending_episodes(),
      .prior_episode_length =
          episode_length_estimate_ > 0
              ? episode_length_estimate_
              : static_cast<double>(std::max(spec_.max_episode_steps, 1)),
      // Work near an iteration's end is spread over workers, not processes.
      .live_workers = LiveWorkers(now)};
  return progress;
}

size_t DistributedSampler::LiveWorkers(Clock::TimePoint now) const {
  size_t workers = 0;
  for (const auto& [actor, seen] : last_seen_)
    workers += Live(actor, now) ? WorkersOf(actor) : 0;
  return workers;
}

bool DistributedSampler::Complete() const {
  return it_->ledger.prefix_transitions() >= it_->budget ||
         (options_.max_episodes != 0 &&
          it_->ledger.prefix_episodes() >= options_.max_episodes);
}

Status DistributedSampler::AssignWork(Clock::TimePoint now) {
  // One assignment per live actor and pass, so that a small iteration (a few
  // assignments in all) is spread over the actors instead of filling the
  // first actor's pipeline.
  bool assigned = true;
  while (assigned && !Complete()) {
    assigned = false;
    for (const auto& [actor, seen] : last_seen_) {
      if (!Live(actor, now) || !Reachable(actor) ||
          it_->ledger.InFlight(actor) >=
              static_cast<int>(WorkersOf(actor)) + kAssignmentsQueuedPerActor ||
          Complete())
        continue;
      REMPS_ASSIGN_OR_RETURN(const bool sent, AssignTo(actor, now));
      if (!sent) return OkStatus();  // nothing more is needed for now
      assigned = true;
    }
  }
  return OkStatus();
}

uint32_t DistributedSampler::WorkersOf(uint32_t actor) const {
  const auto report = actor_report_.find(actor);
  return report == actor_report_.end()
             ? 1
             : std::max<uint32_t>(report->second.workers, 1);
}

bool DistributedSampler::Reachable(uint32_t actor) const {
  const auto participant = participant_of_.find(actor);
  return participant != participant_of_.end() &&
         assignments_->Reaches(participant->second);
}

Result<bool> DistributedSampler::AssignTo(uint32_t actor,
                                          Clock::TimePoint now) {
  Iteration& it = *it_;
  while (!it.redo.empty() && it.ledger.received(it.redo.front()))
    it.redo.pop_front();  // came back late from its first actor after all
  // Episodes of silent actors first, spread over the live workers (a dead
  // actor's share handed to one worker would be the iteration's tail); then
  // new ones as needed.
  size_t episodes = 0;
  if (it.redo.empty()) {
    episodes = it.rounds.Next(Progress(now), it.sizing);
  } else {
    const size_t workers = std::max<size_t>(LiveWorkers(now), 1);
    episodes = std::min({it.redo.size(), it.sizing.max_episodes,
                         (it.redo.size() + workers - 1) / workers});
  }
  if (it.redo.empty() && options_.max_episodes != 0) {
    episodes =
        std::min<size_t>(episodes, options_.max_episodes - it.next_episode);
  }
  if (episodes == 0) return false;
  AssignmentMessage assignment{.run_id = options_.run_id,
                               .actor_id = actor,
                               .iteration = it.number,
                               .policy_version = it.number,
                               .configuration_version = it.number,
                               .sequence_number = next_assignment_sequence_++};
  while (assignment.episode_ids.size() < episodes) {
    if (!it.redo.empty()) {
      assignment.episode_ids.push_back(it.redo.front());
      it.redo.pop_front();
    } else {
      assignment.episode_ids.push_back(it.next_episode++);
    }
  }
  REMPS_RETURN_IF_ERROR(PublishWithRetry(*assignments_, assignment,
                                         "an assignment", options_.cancelled));
  it.ledger.Assign(assignment.sequence_number, actor, assignment.episode_ids);
  it.sent_at[assignment.sequence_number] = now;
  return true;
}

std::vector<uint32_t> DistributedSampler::TakeReports(Clock::TimePoint now) {
  std::vector<uint32_t> restarted;
  while (auto delivery = reports_->Take()) {
    if (!delivery->message) continue;
    ProcessReport& report = *delivery->message;
    if (report.run_id != options_.run_id ||
        report.role != ProcessReport::Role::kActor)
      continue;
    const uint32_t actor = report.process_id;
    if (actor == kUnassignedActorId) {
      GrantId(delivery->sender);
      continue;
    }
    // A report under another actor's id would make the learner take the
    // real one for a contender and dismiss it.
    if (!ProvenActor(delivery->sender, actor)) {
      if (impersonating_reporters_.insert(delivery->sender).second) {
        spdlog::warn(
            "ignoring the reports of a participant authenticated as {} that "
            "reports as actor {}",
            AuthenticatedAs(delivery->sender), actor);
      }
      continue;
    }
    const auto known = participant_of_.find(actor);
    if (known != participant_of_.end() && known->second != delivery->sender) {
      if (Live(actor, now)) {
        HearContender(actor, delivery->sender, now);
        continue;
      }
      // The actor's process was restarted: it starts its sequence anew.
      spdlog::info("actor {} restarted; it rejoins", actor);
      known->second = delivery->sender;
      last_sequence_.erase(actor);
      contender_of_.erase(actor);
      steps_of_.erase(actor);
      restarted.push_back(actor);
    }
    participant_of_.emplace(actor, delivery->sender);
    last_seen_[actor] = now;
    NoteProgress(actor, report.steps_simulated, now);
    actor_report_[actor] = std::move(report);
  }
  return restarted;
}

void DistributedSampler::NoteProgress(uint32_t actor, uint64_t steps,
                                      Clock::TimePoint now) {
  auto known = steps_of_.find(actor);
  if (known == steps_of_.end()) {
    steps_of_[actor] = {.steps = steps, .since = now};
    return;
  }
  if (steps == known->second.steps) return;
  known->second = {.steps = steps, .since = now};
  // Steps are progress: a slow simulator keeps the iteration alive between
  // its batches.
  if (it_ && phase_ == Phase::kCollecting) it_->last_progress = now;
}

bool DistributedSampler::Stepping(uint32_t actor, Clock::TimePoint now) const {
  const auto known = steps_of_.find(actor);
  return known != steps_of_.end() &&
         now - known->second.since <= options_.assignment_timeout;
}

void DistributedSampler::KeepActorsHearing(Clock::TimePoint now) {
  if (last_keepalive_ && now - *last_keepalive_ < options_.keepalive_period)
    return;
  last_keepalive_ = now;
  // Addressed to no actor: every actor of the run hears its learner, and
  // none takes it for work. Advisory: the next one follows.
  (void)assignments_->Publish({.run_id = options_.run_id,
                               .actor_id = kUnassignedActorId,
                               .sequence_number = next_assignment_sequence_++});
}

void DistributedSampler::GrantId(const ParticipantId& sender) {
  auto granted = granted_.find(sender);
  if (granted == granted_.end()) {
    std::set<uint32_t> taken;
    for (const auto& [actor, participant] : participant_of_)
      taken.insert(actor);
    for (const auto& [actor, contender] : contender_of_) taken.insert(actor);
    for (const auto& [participant, actor] : granted_) taken.insert(actor);
    uint32_t id = 0;
    while (taken.count(id)) ++id;
    granted = granted_.emplace(sender, id).first;
    spdlog::info("actor id {} granted to an actor started without one", id);
  }
  // Advisory like a report: if it cannot be queued, the next report asks again.
  (void)assignments_->Publish({.run_id = options_.run_id,
                               .actor_id = granted->second,
                               .sequence_number = next_assignment_sequence_++,
                               .granted = sender});
}

void DistributedSampler::HearContender(uint32_t actor,
                                       const ParticipantId& sender,
                                       Clock::TimePoint now) {
  const auto [entry, fresh] = contender_of_.try_emplace(
      actor, Contender{.participant = sender, .first_heard = now});
  Contender& contender = entry->second;
  if (!fresh && contender.participant != sender)
    contender = {.participant = sender, .first_heard = now};
  // Within actor_timeout of its first report the newcomer may be the actor
  // restarted while its old process still counts as live.
  if (now - contender.first_heard <= options_.actor_timeout) return;
  // Told again while it goes on reporting, in case it missed the first word.
  if (contender.dismissed_at &&
      now - *contender.dismissed_at < options_.assignment_timeout)
    return;
  if (!assignments_->Reaches(sender)) return;
  if (!contender.dismissed_at) {
    spdlog::warn(
        "impersonation: a second process uses actor id {} while the first is "
        "alive; it is told to exit",
        actor);
  }
  const AssignmentMessage dismissal{
      .run_id = options_.run_id,
      .actor_id = actor,
      .sequence_number = next_assignment_sequence_++,
      .dismissed = sender};
  // Advisory like a report: if it cannot be queued, the next report retries.
  if (assignments_->Publish(dismissal)) contender.dismissed_at = now;
}

TransportStats DistributedSampler::TransportStatsAt(
    Clock::TimePoint now) const {
  TransportStats stats;
  stats.late_batches = accounting_.late;
  stats.rejected_batches = accounting_.rejected_total();
  for (const auto& [actor, seen] : last_seen_) {
    ActorStats a{.actor_id = actor,
                 .last_seen_s = Seconds(now - seen),
                 .live = Live(actor, now)};
    const auto report = actor_report_.find(actor);
    if (report != actor_report_.end()) {
      a.transitions = report->second.transitions;
      a.episodes = report->second.episodes;
      a.transitions_per_second = report->second.transitions_per_second;
      a.idle_share = report->second.idle_share;
      a.policy_version = report->second.policy_version;
      a.configuration_version = report->second.configuration_version;
    }
    stats.live_actors += a.live;
    stats.actors.push_back(a);
  }
  return stats;
}

ProcessReport DistributedSampler::WaitingReport(std::string message) const {
  ProcessReport report = last_iteration_report_;
  report.run_id = options_.run_id;
  report.role = ProcessReport::Role::kLearner;
  report.transitions = ingested_;
  report.message = std::move(message);
  return report;
}

void DistributedSampler::PublishReport(const ProcessReport& report) {
  // Reports are advisory (bus.h).
  (void)own_reports_->Publish(report);
}

void DistributedSampler::ReportIteration(const IterationStats& times,
                                         const SampleStats& stats) {
  ProcessReport report{.run_id = options_.run_id,
                       .role = ProcessReport::Role::kLearner,
                       .iteration = times.iteration,
                       .policy_version = times.iteration,
                       .configuration_version = times.iteration,
                       .transitions = ingested_,
                       .collection_s = times.collection_s,
                       .optimisation_s = times.optimisation_s,
                       .projection_s = times.projection_s,
                       .message = "iteration done",
                       .completed_iterations = times.iteration + 1,
                       .return_mean = times.return_mean,
                       .reward_mean = times.reward_mean,
                       .j_exact = times.j_exact,
                       .eta = times.eta,
                       .kl = times.kl,
                       .ess = times.ess,
                       .primal = times.primal};
  if (stats.transport) {
    report.transitions_per_second = stats.transport->ingest_per_second;
    report.publication_s = stats.transport->publication_s;
    report.live_actors = stats.transport->live_actors;
    report.late_batches = stats.transport->late_batches;
    report.rejected_batches = stats.transport->rejected_batches;
  }
  for (const BatchRejection kind : kAllBatchRejections)
    report.rejected_by_kind.push_back(accounting_.rejected[kind]);
  last_iteration_report_ = report;
  PublishReport(report);
}

}  // namespace remps
