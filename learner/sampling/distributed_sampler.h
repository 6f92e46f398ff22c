// The distributed sampler: the Sampler interface (sampler.h) over the message
// bus. For iteration k it proposes ω_k to the configurator and waits for its
// decision — the samples are drawn under the ω it applied, which it may have
// clipped (reported in SampleStats::applied_omega) — publishes θ_k, hands
// episode indices in small blocks to the live actors, validates every batch
// that comes back (common/transport/batch_validation.h), and assembles the
// sample set in episode order, cut at the budget — the same set the in-process
// sampler builds, whatever the number of actors and however their timing
// falls. Episodes of an actor that goes silent, of an assignment with no
// answer, and of an actor whose id passed to a new process are handed to the
// others.
//
// Collect() runs Begin(), Advance() until it returns true, and Finish(),
// waiting on the bus between passes. Tests call the three steps themselves,
// interleaved with the other roles' steps, under a ManualClock.
//
// Thread safety: one thread.

#ifndef REMPS_LEARNER_SAMPLING_DISTRIBUTED_SAMPLER_H_
#define REMPS_LEARNER_SAMPLING_DISTRIBUTED_SAMPLER_H_

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "common/base/clock.h"
#include "common/cmdp/conf_mdp.h"
#include "common/transport/batch_validation.h"
#include "common/transport/bus.h"
#include "learner/sampling/assignment_sizing.h"
#include "learner/sampling/episode_ledger.h"
#include "learner/sampling/sampler.h"

namespace remps {

using RejectionCounts = std::map<BatchRejection, uint64_t>;

// The batches the learner did not use, over the run. Late batches are
// expected: work an actor finished after its iteration's sample set was
// complete. Rejections are not.
struct BatchAccounting {
  uint64_t late = 0;
  RejectionCounts rejected;
  uint64_t rejected_total() const;
};

struct DistributedSamplerOptions {
  std::string run_id;
  // In a secured run, the actor each sender is authenticated as (none: a
  // participant of no actor identity): a batch or report under another actor
  // id is refused as impersonation. Empty (unsecured runs): ids are taken as
  // given.
  std::function<std::optional<uint32_t>(const ParticipantId&)>
      authenticated_actor;
  // The first collection starts once this many actors were heard of (so that
  // every machine of a deployment takes part from the start), or after
  // progress_timeout with those that were; 0: at once.
  uint32_t min_actors = 0;
  // Episodes per iteration (0: none): the sample set is episodes 0 … n−1 in
  // full, and the budget must hold them.
  uint64_t max_episodes = 0;
  // An actor silent for longer is presumed dead; its episodes go to the others.
  // Actors report at least every 200 ms while alive.
  std::chrono::milliseconds actor_timeout{1000};
  // No batch and no step of any actor's simulators for longer fails the
  // iteration.
  std::chrono::milliseconds progress_timeout = kDefaultProgressTimeout;
  // An assignment of a live actor with no answer for this long (or longer,
  // for a slow actor: AssignmentDeadline()) is presumed lost and handed to
  // the others — unless the actor's simulators stepped within this time too
  // (ProcessReport::steps_simulated): a slow actor is not a stuck one.
  // Honest assignments of in-process simulators take milliseconds.
  std::chrono::milliseconds assignment_timeout{5000};
  // While it waits for the configurator or collects, the learner tells every
  // actor it is there this often (an assignment addressed to no actor), so
  // that a long wait is never taken for a learner gone.
  std::chrono::milliseconds keepalive_period{5000};
  // While waiting for the configurator: how often the learner reports so,
  // and how often it warns in the log.
  std::chrono::milliseconds waiting_report_period{1000};
  std::chrono::milliseconds waiting_warning_period{10000};
  // True when the process is shutting down: every wait ends with kUnavailable.
  std::function<bool()> cancelled = [] { return false; };
  // The run's unused batches, kept here so that the caller can report them
  // after the run (shared with the sampler).
  std::shared_ptr<BatchAccounting> accounting =
      std::make_shared<BatchAccounting>();
};

// Whether `spec`'s transitions can travel in batches (kMaxWireDim): an
// environment whose observations or actions are larger runs in-process only.
// kInvalidArgument naming the sizes and the remedy otherwise.
Status CheckTransitionsFitTheWire(const EnvSpec& spec);

class DistributedSampler final : public Sampler {
 public:
  // The bus and the clock must outlive the sampler. Fails as
  // CheckTransitionsFitTheWire does.
  static Result<std::unique_ptr<DistributedSampler>> Create(
      Bus& bus, const DistributedSamplerOptions& options, const EnvSpec& spec,
      const Clock& clock = SteadyClock());
  ~DistributedSampler() override;

  Result<SampleStats> Collect(std::span<const double> theta,
                              std::span<const double> omega, uint64_t iteration,
                              TransitionBatch& out) override;

  // Publishes the learner's report: the iteration's time split and transport
  // stats.
  void ReportIteration(const IterationStats& times,
                       const SampleStats& stats) override;

  // The steps of Collect. Begin() keeps `out` until Finish().
  void Begin(std::span<const double> theta, std::span<const double> omega,
             uint64_t iteration, TransitionBatch& out);
  // One pass without blocking; true once the sample set is complete. Fails if
  // the configurator rejects ω, if no actor joins, if no batch comes for
  // progress_timeout, or on shutdown.
  Result<bool> Advance();
  Result<SampleStats> Finish();

 private:
  enum class Phase { kAwaitingActors, kAwaitingDecision, kCollecting };
  struct Iteration;  // one collection's bookkeeping (distributed_sampler.cc)

  DistributedSampler(const DistributedSamplerOptions& options, EnvSpec spec,
                     const Clock& clock);

  // The phases of Advance().
  Status AwaitActors(Clock::TimePoint now);
  Status Propose(Clock::TimePoint now);
  Result<bool> AwaitDecision(Clock::TimePoint now);
  Status StartCollection(Clock::TimePoint now);
  Result<bool> CollectPass(Clock::TimePoint now);
  void WaitForTraffic();

  // Takes the reports that arrived: actors' liveness and stats. Returns the
  // actors whose id passed to a new process (a restart): the old process's
  // assignments will never be answered.
  std::vector<uint32_t> TakeReports(Clock::TimePoint now);
  // A report under the live id `actor` from a participant that does not hold
  // it: a restart while the old process still counts as live, or — once both
  // were heard for longer than actor_timeout — a second process using the id,
  // which is logged as an impersonation and told to exit.
  void HearContender(uint32_t actor, const ParticipantId& sender,
                     Clock::TimePoint now);
  // An actor that started without an id (kUnassignedActorId) gets the lowest
  // id no participant of the run has used, on the assignments topic; the same
  // one each time it asks.
  void GrantId(const ParticipantId& sender);
  void TakeBatches(Clock::TimePoint now);
  void Accept(BatchMessage message, const ParticipantId& sender,
              Clock::TimePoint now);
  BatchVerdict Judge(const BatchMessage& message,
                     const ParticipantId& sender) const;
  // Whether `sender` may speak as `actor` (always, in an unsecured run), and
  // what it is authenticated as, for messages.
  bool ProvenActor(const ParticipantId& sender, uint32_t actor) const;
  std::string AuthenticatedAs(const ParticipantId& sender) const;
  void CountUnused(BatchRejection kind, const BatchMessage* message,
                   const ParticipantId& sender, const std::string& why);
  void AssembleReceivedPrefix();
  void ReassignLostAssignments(Clock::TimePoint now);
  void ReassignSilentActors(Clock::TimePoint now);
  // "actor K: why" when actor's latest report says its last assignment
  // failed.
  std::optional<std::string> FailureOf(uint32_t actor) const;
  // The first live actor's failure when every live actor's last assignment,
  // one of this iteration's, failed (an environment that fails wherever it
  // runs): the run stops with it instead of reassigning the work for ever.
  std::optional<std::string> EveryLiveActorFailed(Clock::TimePoint now) const;
  std::optional<std::string> AnActorsFailure() const;
  // Withdraws the unfinished work of `actor` for others to redo; `why` goes
  // to the log.
  void RedoWorkOf(uint32_t actor, const std::string& why);
  // Whether the sample set is final.
  bool Complete() const;
  Status AssignWork(Clock::TimePoint now);
  // Whether assignments published now reach `actor`: the assignment topic is
  // volatile, and an actor is heard (its report) before the learner's
  // assignment publisher has matched its subscriber.
  bool Reachable(uint32_t actor) const;
  bool Live(uint32_t actor, Clock::TimePoint now) const;
  // The rollout workers `actor` reported (1 before its first report).
  uint32_t WorkersOf(uint32_t actor) const;
  // The rollout workers of the live actors.
  size_t LiveWorkers(Clock::TimePoint now) const;
  // Records `actor`'s reported step count; a change is progress.
  void NoteProgress(uint32_t actor, uint64_t steps, Clock::TimePoint now);
  // Whether `actor`'s simulators stepped within assignment_timeout.
  bool Stepping(uint32_t actor, Clock::TimePoint now) const;
  // Publishes a keepalive for the actors if keepalive_period has passed.
  void KeepActorsHearing(Clock::TimePoint now);
  // Sends `actor` its next assignment; false if no more work is needed now.
  Result<bool> AssignTo(uint32_t actor, Clock::TimePoint now);
  CollectionProgress Progress(Clock::TimePoint now) const;
  TransportStats TransportStatsAt(Clock::TimePoint now) const;
  void PublishReport(const ProcessReport& report);
  // A report while the learner waits: the last iteration's figures (so that
  // the run's counters never seem to go back) with `message`.
  ProcessReport WaitingReport(std::string message) const;

  DistributedSamplerOptions options_;
  EnvSpec spec_;
  const Clock& clock_;
  std::unique_ptr<Publisher<ParameterMessage>> parameters_;
  std::unique_ptr<Publisher<ConfigurationMessage>> proposals_;
  std::unique_ptr<Subscriber<ConfigurationMessage>> decisions_;
  std::unique_ptr<Publisher<AssignmentMessage>> assignments_;
  std::unique_ptr<Subscriber<BatchMessage>> batches_;
  std::unique_ptr<Subscriber<ProcessReport>> reports_;
  std::unique_ptr<Publisher<ProcessReport>> own_reports_;

  Phase phase_ = Phase::kAwaitingActors;
  std::unique_ptr<Iteration> it_;
  std::map<uint32_t, ProcessReport> actor_report_;  // the latest of each
  ProcessReport last_iteration_report_;  // what ReportIteration published
  std::map<uint32_t, Clock::TimePoint> last_seen_;
  std::map<uint32_t, uint64_t> last_sequence_;
  // Each actor's last reported step count and when it last changed.
  struct StepCount {
    uint64_t steps = 0;
    Clock::TimePoint since;
  };
  std::map<uint32_t, StepCount> steps_of_;
  std::optional<Clock::TimePoint> last_keepalive_;
  // The participant behind each actor id, from its first report or accepted
  // batch: batches under that id from any other participant are an
  // impersonation — unless the first fell silent, then the newcomer is the
  // actor restarted.
  std::map<uint32_t, ParticipantId> participant_of_;
  // Senders whose reports claim an actor id they are not authenticated as
  // (logged once each).
  std::set<ParticipantId> impersonating_reporters_;
  // A second participant reporting under a live actor id, since when, and
  // when it was last told to exit.
  struct Contender {
    ParticipantId participant{};
    Clock::TimePoint first_heard;
    std::optional<Clock::TimePoint> dismissed_at;
  };
  std::map<uint32_t, Contender> contender_of_;
  // The ids granted to actors that started without one, by participant: a
  // participant keeps its id when it asks again (it missed the grant).
  std::map<ParticipantId, uint32_t> granted_;
  uint64_t next_assignment_sequence_ = 0;
  // Mean episode length of the last iteration (0 before the first): sizes the
  // next iteration's first assignments.
  double episode_length_estimate_ = 0;
  uint64_t ingested_ = 0;  // accepted transitions since the sampler started
  bool actors_joined_ = false;
  std::optional<Clock::TimePoint> actors_deadline_, last_waiting_report_,
      awaiting_actors_since_;
  BatchAccounting& accounting_;  // *options_.accounting
};

}  // namespace remps

#endif  // REMPS_LEARNER_SAMPLING_DISTRIBUTED_SAMPLER_H_
