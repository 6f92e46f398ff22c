#include "learner/dds_sampler.h"

#include <spdlog/spdlog.h>

#include <deque>
#include <set>
#include <thread>

#include "common/base/process.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/remps_bus.h"
#include "learner/assignment_sizing.h"
#include "learner/episode_ledger.h"

namespace remps {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// Transitions per assignment the learner aims for: large enough to amortise a
// message, small enough to spread an iteration over every actor — and a batch
// within half of the shared-memory profile's 1 MiB message
// (deploy/dds/profiles.xml), header and encapsulation included.
constexpr size_t kTransitionsPerAssignment = 8000;
constexpr size_t kMaxBatchBytes = 512 * 1024;
constexpr int kAssignmentsInFlightPerActor = 4;
constexpr size_t kMaxEpisodesPerAssignment = 4096;
// An assignment of a live actor with no answer for this long (or longer, for
// a slow actor: AssignmentDeadline()) is presumed lost and handed to the
// others. Honest assignments of in-process simulators take milliseconds.
constexpr auto kAssignmentTimeout = std::chrono::milliseconds(5000);

// The participant part (GUID prefix) of a writer's GUID: an actor's status and
// batch writers share it.
std::array<uint8_t, 12> ParticipantOf(const std::array<uint8_t, 16>& guid) {
  std::array<uint8_t, 12> prefix;
  std::copy(guid.begin(), guid.begin() + 12, prefix.begin());
  return prefix;
}

}  // namespace

Result<std::unique_ptr<DdsSampler>> DdsSampler::Create(
    const DdsSamplerOptions& options, const EnvSpec& spec) {
  auto sampler = std::unique_ptr<DdsSampler>(new DdsSampler(options, spec));
  REMPS_ASSIGN_OR_RETURN(
      sampler->participant_,
      DdsParticipant::Create(options.domain_id, options.profiles,
                             options.participant_profile));
  DdsParticipant& bus = *sampler->participant_;
  REMPS_ASSIGN_OR_RETURN(sampler->parameters_,
                         bus.CreateWriter<wire::ParameterUpdatePubSubType>(
                             topics::kParameters, topics::kLatestProfile));
  REMPS_ASSIGN_OR_RETURN(
      sampler->proposals_,
      bus.CreateWriter<wire::ConfigurationProposalPubSubType>(
          topics::kProposals, topics::kLatestProfile));
  REMPS_ASSIGN_OR_RETURN(sampler->configurations_,
                         bus.CreateReader<wire::AppliedConfigurationPubSubType>(
                             topics::kConfigurations, topics::kLatestProfile));
  REMPS_ASSIGN_OR_RETURN(sampler->assignments_,
                         bus.CreateWriter<wire::WorkAssignmentPubSubType>(
                             topics::kAssignments, topics::kCommandProfile));
  REMPS_ASSIGN_OR_RETURN(sampler->batches_,
                         bus.CreateReader<wire::TransitionBatchPubSubType>(
                             topics::kTransitions, topics::kStreamProfile));
  REMPS_ASSIGN_OR_RETURN(sampler->status_,
                         bus.CreateReader<wire::ProcessStatusPubSubType>(
                             topics::kStatus, topics::kCommandProfile));
  REMPS_ASSIGN_OR_RETURN(sampler->own_status_,
                         bus.CreateWriter<wire::ProcessStatusPubSubType>(
                             topics::kStatus, topics::kCommandProfile));
  return sampler;
}

DdsSampler::DdsSampler(const DdsSamplerOptions& options, EnvSpec spec)
    : options_(options), spec_(std::move(spec)) {}

Result<std::vector<double>> DdsSampler::ApplyConfiguration(
    std::span<const double> omega, uint64_t version) {
  wire::ConfigurationProposal proposal;
  ToWire(ConfigurationMessage{.run_id = options_.run_id,
                              .version = version,
                              .omega = {omega.begin(), omega.end()},
                              .reason = "learner"},
         proposal);
  REMPS_RETURN_IF_ERROR(proposals_->Write(proposal));
  wire::AppliedConfiguration sample;
  const auto start = Clock::now();
  auto last_status = start, last_warning = start;
  // No deadline: a configurator that is down, or an operator deciding on a
  // manual approval, holds the run, but never ends it.
  while (true) {
    if (ShutdownRequested())
      return MakeError(ErrorCode::kUnavailable, "shutting down");
    const auto now = Clock::now();
    if (now - last_status > 1s) {
      PublishStatus({.run_id = options_.run_id,
                     .role = StatusMessage::Role::kLearner,
                     .iteration = version,
                     .transitions = ingested_,
                     .message = "waiting for the configurator to apply omega"});
      last_status = now;
    }
    if (now - last_warning > 10s) {
      spdlog::warn(
          "iteration {}: still no applied configuration after {:.0f} s (is "
          "remps-configurator running? does it wait for `remps approve`?)",
          version, std::chrono::duration<double>(now - start).count());
      last_warning = now;
    }
    configurations_->WaitForData(100ms);
    while (configurations_->Take(sample)) {
      auto applied = FromWire(sample);
      if (!applied || applied->run_id != options_.run_id ||
          applied->version != version)
        continue;
      if (applied->status == ConfigurationMessage::Status::kRejected) {
        return FailedPreconditionError(
            "the configurator rejected omega of iteration " +
            std::to_string(version) + ": " + applied->reason);
      }
      if (applied->omega.size() != omega.size()) {
        return FailedPreconditionError(
            "the configurator applied an omega of the wrong size in "
            "iteration " +
            std::to_string(version));
      }
      if (applied->status == ConfigurationMessage::Status::kAppliedClipped) {
        spdlog::info("iteration {}: the configurator clipped omega ({})",
                     version, applied->reason);
      }
      return std::move(applied->omega);
    }
  }
}

// What one iteration's collection has seen and asked for so far.
struct DdsSampler::Iteration {
  uint64_t number = 0;
  BatchExpectation expected;
  AssignmentSizing sizing;
  EpisodeLedger ledger;
  std::vector<BatchMessage> messages;  // accepted batches, in arrival order
  std::deque<uint64_t> redo;           // episodes of silent actors
  std::map<uint64_t, Clock::time_point> sent_at;  // by assignment sequence
  uint64_t next_episode = 0;
  Clock::time_point last_progress;
};

Result<SampleStats> DdsSampler::Collect(std::span<const double> theta,
                                        std::span<const double> omega,
                                        uint64_t iteration,
                                        TransitionBatch& out) {
  REMPS_RETURN_IF_ERROR(AwaitActors());
  const auto publication_start = Clock::now();
  REMPS_ASSIGN_OR_RETURN(std::vector<double> applied_omega,
                         ApplyConfiguration(omega, iteration));
  wire::ParameterUpdate update;
  ToWire(ParameterMessage{.run_id = options_.run_id,
                          .version = iteration,
                          .theta = {theta.begin(), theta.end()}},
         update);
  REMPS_RETURN_IF_ERROR(parameters_->Write(update));
  const auto collection_start = Clock::now();

  const size_t budget = out.capacity();
  const size_t max_steps =
      static_cast<size_t>(std::max(spec_.max_episode_steps, 1));
  Iteration it;
  it.number = iteration;
  it.sizing = {.target_transitions = TransitionsPerAssignment(
                   spec_.observation_space.dim(), spec_.action_space.dim(),
                   kMaxBatchBytes, kTransitionsPerAssignment),
               .max_episodes = kMaxEpisodesPerAssignment};
  it.last_progress = collection_start;
  it.expected.run_id = options_.run_id;
  it.expected.policy_version = iteration;
  it.expected.configuration_version = iteration;
  it.expected.max_transitions = it.sizing.max_episodes * max_steps;
  it.expected.spec = &spec_;
  // The sample set grows as the prefix of received episodes does, so that
  // little copying is left once the last batch is in.
  out.Clear();
  uint64_t assembled = 0;  // episodes copied into `out`
  const auto assemble = [&] {
    for (; assembled < it.ledger.prefix_episodes() && !out.full();
         ++assembled) {
      const EpisodeLedger::Slice& slice = it.ledger.slice(assembled);
      out.AppendRange(it.messages[slice.message].batch, slice.begin,
                      std::min(slice.length, out.capacity() - out.size()));
    }
  };
  while (!Complete(it, budget)) {
    if (ShutdownRequested())
      return MakeError(ErrorCode::kUnavailable, "shutting down");
    const auto now = Clock::now();
    // A restarted actor never got its old process's assignments.
    for (const uint32_t actor : TakeStatus(now))
      RedoWorkOf(it, actor, "restarted");
    TakeBatches(it, now);
    assemble();
    ReassignSilentActors(it, now);
    REMPS_RETURN_IF_ERROR(AssignWork(it, budget, now));
    if (Clock::now() - it.last_progress > options_.progress_timeout) {
      return MakeError(ErrorCode::kDeadlineExceeded,
                       "no batches for " +
                           std::to_string(options_.progress_timeout.count()) +
                           " ms in iteration " + std::to_string(iteration) +
                           " (" + std::to_string(last_seen_.size()) +
                           " actors seen)");
    }
    if (!Complete(it, budget)) batches_->WaitForData(10ms);
  }

  assemble();
  if (out.full() && out.done(out.size() - 1) == DoneFlag::kRunning)
    out.MarkLastAsBudgetCut();
  // The batches' memory carries the next iteration's batches.
  spare_storage_.clear();
  for (BatchMessage& message : it.messages)
    spare_storage_.push_back(std::move(message.batch).ReleaseColumns());
  const CollectionProgress progress = Progress(it, budget, Clock::now());
  episode_length_estimate_ = EstimatedEpisodeLength(progress);
  const auto end = Clock::now();
  SampleStats stats = ComputeSampleStats(out);
  stats.transport = Figures(end);
  stats.applied_omega = std::move(applied_omega);
  stats.transport->publication_s =
      std::chrono::duration<double>(collection_start - publication_start)
          .count();
  const double collection_s =
      std::chrono::duration<double>(end - collection_start).count();
  ingested_ += progress.received_transitions;
  stats.transport->ingest_per_second =
      collection_s > 0 ? progress.received_transitions / collection_s : 0;
  return stats;
}

void DdsSampler::CountRejection(BatchRejection kind, const std::string& why) {
  // Logged once per kind. Batches of a finished iteration are routine (the
  // last assignments still running when the budget was complete): information,
  // not a warning.
  if ((*options_.rejections)[kind]++ == 0) {
    spdlog::log(kind == BatchRejection::kStaleVersion ? spdlog::level::info
                                                      : spdlog::level::warn,
                "rejected a batch ({}): {}", BatchRejectionName(kind), why);
  }
}

BatchVerdict DdsSampler::Judge(const Iteration& it, const BatchMessage& message,
                               const std::array<uint8_t, 16>& writer) const {
  BatchVerdict verdict = ValidateBatch(message, it.expected, last_sequence_);
  // Only episodes assigned to this actor may enter: a well-formed batch from a
  // participant that was not asked would otherwise be taken as data.
  for (size_t i = 0; verdict.accepted && i < message.batch.size(); ++i) {
    const uint64_t episode = message.batch.episode_id(i);
    if (!it.ledger.IsAssignedTo(episode, message.actor_id)) {
      verdict = {.accepted = false,
                 .rejection = BatchRejection::kUnassigned,
                 .reason = "actor " + std::to_string(message.actor_id) +
                           " sent episode " + std::to_string(episode) +
                           ", which it was not assigned"};
    }
  }
  const auto owner = participant_of_.find(message.actor_id);
  if (verdict.accepted && owner != participant_of_.end() &&
      owner->second != ParticipantOf(writer)) {
    verdict = {.accepted = false,
               .rejection = BatchRejection::kImpersonation,
               .reason = "actor id " + std::to_string(message.actor_id) +
                         " is already used by another writer"};
  }
  return verdict;
}

void DdsSampler::TakeBatches(Iteration& it, Clock::time_point now) {
  std::array<uint8_t, 16> writer{};
  while (true) {
    // A sample whose arrays were taken over gets a spent batch's memory.
    if (batch_sample_.s().capacity() == 0 && !spare_storage_.empty()) {
      LendStorage(spare_storage_.back(), batch_sample_);
      spare_ids_ = std::move(spare_storage_.back().episode_ids);
      spare_storage_.pop_back();
    }
    if (!batches_->Take(batch_sample_, &writer)) break;
    // Takes over the sample's arrays (its header stays for the checks below).
    auto message = FromWire(std::move(batch_sample_), std::move(spare_ids_));
    if (!message) {
      const bool absurd =
          batch_sample_.num_transitions() > kMaxWireTransitions ||
          batch_sample_.state_dim() > kMaxWireDim ||
          batch_sample_.action_dim() > kMaxWireDim;
      CountRejection(absurd ? BatchRejection::kAbsurdSize
                            : BatchRejection::kWrongDimensions,
                     message.error().message());
      continue;
    }
    const BatchVerdict verdict = Judge(it, *message, writer);
    if (!verdict.accepted) {
      CountRejection(verdict.rejection, verdict.reason);
      continue;
    }
    last_sequence_[message->actor_id] = message->sequence_number;
    participant_of_.emplace(message->actor_id, ParticipantOf(writer));
    last_seen_[message->actor_id] = now;
    it.last_progress = now;
    const TransitionBatch& b = message->batch;
    for (size_t i = 0; i < b.size();) {
      size_t j = i;
      while (j < b.size() && b.episode_id(j) == b.episode_id(i)) ++j;
      it.ledger.Receive(
          b.episode_id(i),
          {.message = it.messages.size(), .begin = i, .length = j - i});
      i = j;
    }
    it.messages.push_back(std::move(*message));
  }
}

void DdsSampler::ReassignSilentActors(Iteration& it, Clock::time_point now) {
  for (const auto& [sequence, actor] : it.ledger.Outstanding()) {
    const auto status = actor_status_.find(actor);
    const auto deadline = AssignmentDeadline(
        static_cast<size_t>(it.ledger.InFlight(actor)),
        it.sizing.target_transitions,
        status == actor_status_.end() ? 0
                                      : status->second.transitions_per_second,
        kAssignmentTimeout);
    if (now - it.sent_at[sequence] <= deadline) continue;
    const std::vector<uint64_t> missing =
        it.ledger.WithdrawAssignment(sequence);
    it.redo.insert(it.redo.end(), missing.begin(), missing.end());
    spdlog::warn(
        "assignment {} to actor {} had no answer for {:.1f} s; its {} "
        "episodes go to the others",
        sequence, actor, std::chrono::duration<double>(deadline).count(),
        missing.size());
  }
  for (const uint32_t actor : it.ledger.ActorsWithWork()) {
    const auto seen = last_seen_.find(actor);
    if (seen != last_seen_.end() &&
        now - seen->second <= options_.actor_timeout)
      continue;
    RedoWorkOf(
        it, actor,
        fmt::format(
            "silent for {:.2f} s",
            seen == last_seen_.end()
                ? 0.0
                : std::chrono::duration<double>(now - seen->second).count()));
  }
}

void DdsSampler::RedoWorkOf(Iteration& it, uint32_t actor,
                            const std::string& why) {
  const std::vector<uint64_t> missing = it.ledger.Withdraw(actor);
  if (missing.empty()) return;
  it.redo.insert(it.redo.end(), missing.begin(), missing.end());
  spdlog::warn("actor {} {}; its {} episodes go to the others", actor, why,
               missing.size());
}

CollectionProgress DdsSampler::Progress(const Iteration& it, size_t budget,
                                        Clock::time_point now) const {
  CollectionProgress progress{
      .budget = budget,
      .received_transitions = it.ledger.received_transitions(),
      .received_episodes = it.ledger.received_episodes(),
      .pending_episodes = it.ledger.pending_episodes(),
      .prior_episode_length =
          episode_length_estimate_ > 0
              ? episode_length_estimate_
              : static_cast<double>(std::max(spec_.max_episode_steps, 1)),
      .live_actors = 0};
  for (const auto& [actor, seen] : last_seen_)
    progress.live_actors += now - seen <= options_.actor_timeout;
  return progress;
}

bool DdsSampler::Complete(const Iteration& it, size_t budget) const {
  return it.ledger.prefix_transitions() >= budget ||
         (options_.max_episodes != 0 &&
          it.ledger.prefix_episodes() >= options_.max_episodes);
}

Status DdsSampler::AssignWork(Iteration& it, size_t budget,
                              Clock::time_point now) {
  // One assignment per live actor and pass, so that a small iteration (a few
  // assignments in all) is spread over the actors instead of filling the
  // first actor's pipeline.
  bool assigned = true;
  while (assigned && !Complete(it, budget)) {
    assigned = false;
    for (const auto& [actor, seen] : last_seen_) {
      if (now - seen > options_.actor_timeout || !Reachable(actor) ||
          it.ledger.InFlight(actor) >= kAssignmentsInFlightPerActor ||
          Complete(it, budget))
        continue;
      REMPS_ASSIGN_OR_RETURN(const bool sent, AssignTo(it, actor, budget, now));
      if (!sent) return OkStatus();  // nothing more is needed for now
      assigned = true;
    }
  }
  return OkStatus();
}

bool DdsSampler::Reachable(uint32_t actor) const {
  const auto participant = participant_of_.find(actor);
  return participant != participant_of_.end() &&
         assignments_->Reaches(participant->second);
}

Result<bool> DdsSampler::AssignTo(Iteration& it, uint32_t actor, size_t budget,
                                  Clock::time_point now) {
  while (!it.redo.empty() && it.ledger.received(it.redo.front()))
    it.redo.pop_front();  // came back late from its first actor after all
  // Episodes of silent actors first, in full; then new ones as needed.
  size_t episodes =
      it.redo.empty()
          ? NextAssignmentEpisodes(Progress(it, budget, now), it.sizing)
          : std::min(it.redo.size(), it.sizing.max_episodes);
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
  wire::WorkAssignment sample;
  ToWire(assignment, sample);
  REMPS_RETURN_IF_ERROR(assignments_->Write(sample));
  it.ledger.Assign(assignment.sequence_number, actor, assignment.episode_ids);
  it.sent_at[assignment.sequence_number] = now;
  return true;
}

Status DdsSampler::AwaitActors() {
  if (actors_joined_) return OkStatus();
  const auto deadline = Clock::now() + options_.progress_timeout;
  while (true) {
    if (ShutdownRequested())
      return MakeError(ErrorCode::kUnavailable, "shutting down");
    const auto now = Clock::now();
    TakeStatus(now);
    const uint32_t live = Figures(now).live_actors;
    if (live >= options_.min_actors) break;
    if (now > deadline) {
      // Better a run with fewer actors than none: the results do not depend
      // on how many there are.
      if (live == 0) {
        return MakeError(ErrorCode::kDeadlineExceeded,
                         "no actor joined within " +
                             std::to_string(options_.progress_timeout.count()) +
                             " ms");
      }
      spdlog::warn(
          "only {} of {} actors joined within {} ms; starting with them", live,
          options_.min_actors, options_.progress_timeout.count());
      break;
    }
    status_->WaitForData(100ms);
  }
  actors_joined_ = true;
  return OkStatus();
}

std::vector<uint32_t> DdsSampler::TakeStatus(Clock::time_point now) {
  std::vector<uint32_t> restarted;
  wire::ProcessStatus sample;
  std::array<uint8_t, 16> writer{};
  while (status_->Take(sample, &writer)) {
    StatusMessage status = FromWire(sample);
    if (status.run_id != options_.run_id ||
        status.role != StatusMessage::Role::kActor)
      continue;
    const uint32_t actor = status.process_id;
    const ParticipantId from = ParticipantOf(writer);
    const auto known = participant_of_.find(actor);
    if (known != participant_of_.end() && known->second != from) {
      const auto seen = last_seen_.find(actor);
      const bool silent = seen == last_seen_.end() ||
                          now - seen->second > options_.actor_timeout;
      if (!silent) continue;  // another participant using a live actor's id
      // The actor's process was restarted: it starts its sequence anew.
      spdlog::info("actor {} restarted; it rejoins", actor);
      known->second = from;
      last_sequence_.erase(actor);
      restarted.push_back(actor);
    }
    participant_of_.emplace(actor, from);
    last_seen_[actor] = now;
    actor_status_[actor] = std::move(status);
  }
  return restarted;
}

TransportFigures DdsSampler::Figures(Clock::time_point now) const {
  TransportFigures figures;
  for (const auto& [kind, count] : *options_.rejections) {
    (kind == BatchRejection::kStaleVersion ? figures.stale_batches
                                           : figures.rejected_batches) += count;
  }
  for (const auto& [actor, seen] : last_seen_) {
    ActorFigures a{
        .actor_id = actor,
        .last_seen_s = std::chrono::duration<double>(now - seen).count(),
        .live = now - seen <= options_.actor_timeout};
    const auto status = actor_status_.find(actor);
    if (status != actor_status_.end()) {
      a.transitions = status->second.transitions;
      a.episodes = status->second.episodes;
      a.transitions_per_second = status->second.transitions_per_second;
      a.idle_share = status->second.idle_share;
      a.policy_version = status->second.policy_version;
      a.configuration_version = status->second.configuration_version;
    }
    figures.live_actors += a.live;
    figures.actors.push_back(a);
  }
  return figures;
}

void DdsSampler::PublishStatus(const StatusMessage& status) {
  wire::ProcessStatus sample;
  ToWire(status, sample);
  // Status is advisory: a full or unmatched status topic never stops a run.
  (void)own_status_->Write(sample);
}

void DdsSampler::ReportIteration(const IterationTimes& times,
                                 const SampleStats& stats) {
  StatusMessage status{.run_id = options_.run_id,
                       .role = StatusMessage::Role::kLearner,
                       .iteration = times.iteration,
                       .policy_version = times.iteration,
                       .configuration_version = times.iteration,
                       .transitions = ingested_,
                       .collection_s = times.collection_s,
                       .optimisation_s = times.optimisation_s,
                       .projection_s = times.projection_s,
                       .message = "iteration done"};
  if (stats.transport) {
    status.transitions_per_second = stats.transport->ingest_per_second;
    status.publication_s = stats.transport->publication_s;
    status.live_actors = stats.transport->live_actors;
    status.stale_batches = stats.transport->stale_batches;
    status.rejected_batches = stats.transport->rejected_batches;
  }
  PublishStatus(status);
}

}  // namespace remps
