// The distributed sampler: the Sampler interface (learner/runner/sampler.h)
// over DDS. For iteration k it proposes ω_k to the configurator and waits for
// it to be applied, publishes θ_k, hands episode indices in small blocks to the
// live actors, validates every batch that comes back
// (common/transport/batch_validation.h), and assembles the sample set in
// episode order, cut at the budget — the same set the in-process sampler
// builds, whatever the number of actors and however their timing falls.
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
#include "learner/runner/sampler.h"
#include "remps_topicsPubSubTypes.h"

namespace remps {

struct DdsSamplerOptions {
  std::string run_id;
  uint32_t domain_id = 0;
  std::string profiles;
  std::chrono::milliseconds actor_timeout{
      2000};  // silent longer: presumed dead
  std::chrono::milliseconds progress_timeout{
      60000};  // no progress longer: fail
};

class DdsSampler final : public Sampler {
 public:
  static Result<std::unique_ptr<DdsSampler>> Create(
      const DdsSamplerOptions& options, const EnvSpec& spec);

  Result<SampleStats> Collect(std::span<const double> theta,
                              std::span<const double> omega, uint64_t iteration,
                              TransitionBatch& out) override;

  // Rejected batches per kind, over the run.
  const std::map<BatchRejection, uint64_t>& rejected() const {
    return rejected_;
  }

 private:
  DdsSampler(const DdsSamplerOptions& options, EnvSpec spec);

  Status ApplyConfiguration(std::span<const double> omega, uint64_t version);

  DdsSamplerOptions options_;
  EnvSpec spec_;
  std::unique_ptr<DdsParticipant> participant_;
  std::unique_ptr<DdsWriter<wire::ParameterUpdate>> parameters_;
  std::unique_ptr<DdsWriter<wire::ConfigurationProposal>> proposals_;
  std::unique_ptr<DdsReader<wire::AppliedConfiguration>> configurations_;
  std::unique_ptr<DdsWriter<wire::WorkAssignment>> assignments_;
  std::unique_ptr<DdsReader<wire::TransitionBatch>> batches_;
  std::unique_ptr<DdsReader<wire::ProcessStatus>> status_;
  std::map<uint32_t, std::chrono::steady_clock::time_point> last_seen_;
  std::map<uint32_t, uint64_t> last_sequence_;
  std::map<BatchRejection, uint64_t> rejected_;
  uint64_t next_assignment_sequence_ = 0;
};

}  // namespace remps

#endif  // REMPS_LEARNER_DDS_SAMPLER_H_
