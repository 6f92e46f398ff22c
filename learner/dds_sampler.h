// The distributed sampler: the Sampler interface (learner/runner/sampler.h)
// over DDS. For iteration k it proposes ω_k to the configurator and waits for
// its decision — the samples are drawn under the ω it applied, which it may
// have clipped (reported in SampleStats::applied_omega) — publishes θ_k, hands
// episode indices in small blocks to the live actors, validates every batch
// that comes back (common/transport/batch_validation.h), and assembles the
// sample set in episode order, cut at the budget — the same set the in-process
// sampler builds, whatever the number of actors and however their timing falls.
// Episodes of an actor that goes silent are handed to the others.

#ifndef REMPS_LEARNER_DDS_SAMPLER_H_
#define REMPS_LEARNER_DDS_SAMPLER_H_

#include <chrono>
#include <map>
#include <memory>
#include <string>

#include "common/cmdp/conf_mdp.h"
#include "common/transport/batch_validation.h"
#include "common/transport/dds/dds_participant.h"
#include "learner/assignment_sizing.h"
#include "learner/runner/sampler.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {

using RejectionCounts = std::map<BatchRejection, uint64_t>;

struct DdsSamplerOptions {
  std::string run_id;
  uint32_t domain_id = 0;
  std::string profiles;
  std::string participant_profile = "remps_shm";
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
  // No batch for longer fails the iteration.
  std::chrono::milliseconds progress_timeout{60000};
  // Rejected batches per kind, over the run (shared so that the caller can
  // report them after the run).
  std::shared_ptr<RejectionCounts> rejections =
      std::make_shared<RejectionCounts>();
};

class DdsSampler final : public Sampler {
 public:
  static Result<std::unique_ptr<DdsSampler>> Create(
      const DdsSamplerOptions& options, const EnvSpec& spec);

  Result<SampleStats> Collect(std::span<const double> theta,
                              std::span<const double> omega, uint64_t iteration,
                              TransitionBatch& out) override;

  // Publishes the learner's status: the iteration's time split and transport
  // figures.
  void ReportIteration(const IterationTimes& times,
                       const SampleStats& stats) override;

 private:
  DdsSampler(const DdsSamplerOptions& options, EnvSpec spec);

  // Proposes ω for `version` and waits for the configurator's decision: the ω
  // it applied (ω itself, or clipped), or an error if it rejected ω.
  Result<std::vector<double>> ApplyConfiguration(std::span<const double> omega,
                                                 uint64_t version);
  // Takes the status messages that arrived: actors' liveness and figures.
  // Returns the actors whose id passed to a new process (a restart): the old
  // process's assignments will never be answered.
  std::vector<uint32_t> TakeStatus(std::chrono::steady_clock::time_point now);
  // Waits (up to progress_timeout) for options_.min_actors live actors; fails
  // only if none came.
  Status AwaitActors();
  TransportFigures Figures(std::chrono::steady_clock::time_point now) const;

  // One iteration's collection, in steps (dds_sampler.cc).
  struct Iteration;
  using Clock = std::chrono::steady_clock;
  void TakeBatches(Iteration& it, Clock::time_point now);
  BatchVerdict Judge(const Iteration& it, const BatchMessage& message,
                     const std::array<uint8_t, 16>& writer) const;
  void CountRejection(BatchRejection kind, const std::string& why);
  void ReassignSilentActors(Iteration& it, Clock::time_point now);
  // Withdraws the unfinished work of `actor` for others to redo; `why` goes
  // to the log.
  void RedoWorkOf(Iteration& it, uint32_t actor, const std::string& why);
  // Whether the sample set of `it` is final.
  bool Complete(const Iteration& it, size_t budget) const;
  Status AssignWork(Iteration& it, size_t budget, Clock::time_point now);
  // Whether assignments written now reach `actor`: the assignment topic is
  // volatile, and an actor is heard (its status) before the learner's
  // assignment writer has matched its reader.
  bool Reachable(uint32_t actor) const;
  // Sends `actor` its next assignment; false if no more work is needed now.
  Result<bool> AssignTo(Iteration& it, uint32_t actor, size_t budget,
                        Clock::time_point now);
  CollectionProgress Progress(const Iteration& it, size_t budget,
                              Clock::time_point now) const;
  void PublishStatus(const StatusMessage& status);

  DdsSamplerOptions options_;
  EnvSpec spec_;
  std::unique_ptr<DdsParticipant> participant_;
  std::unique_ptr<DdsWriter<wire::ParameterUpdate>> parameters_;
  std::unique_ptr<DdsWriter<wire::ConfigurationProposal>> proposals_;
  std::unique_ptr<DdsReader<wire::AppliedConfiguration>> configurations_;
  std::unique_ptr<DdsWriter<wire::WorkAssignment>> assignments_;
  std::unique_ptr<DdsReader<wire::TransitionBatch>> batches_;
  std::unique_ptr<DdsReader<wire::ProcessStatus>> status_;
  std::unique_ptr<DdsWriter<wire::ProcessStatus>> own_status_;
  std::map<uint32_t, StatusMessage> actor_status_;  // the latest of each
  wire::TransitionBatch batch_sample_;              // reused by every take
  // The memory of the last iteration's batches, for the next iteration's:
  // fresh arrays of a batch's size would be page-faulted and zeroed at every
  // take.
  std::vector<TransitionBatch::OwnedColumns> spare_storage_;
  std::vector<uint64_t> spare_ids_;
  std::map<uint32_t, std::chrono::steady_clock::time_point> last_seen_;
  std::map<uint32_t, uint64_t> last_sequence_;
  // The participant (GUID prefix) behind each actor id, from its first status
  // or accepted batch: batches under that id from any other participant are an
  // impersonation — unless the first fell silent, then the newcomer is the
  // actor restarted.
  using ParticipantId = std::array<uint8_t, 12>;
  std::map<uint32_t, ParticipantId> participant_of_;
  uint64_t next_assignment_sequence_ = 0;
  // Mean episode length of the last iteration (0 before the first): sizes the
  // next iteration's first assignments.
  double episode_length_estimate_ = 0;
  uint64_t ingested_ = 0;
  bool actors_joined_ =
      false;  // accepted transitions since the sampler started
};

}  // namespace remps

#endif  // REMPS_LEARNER_DDS_SAMPLER_H_
