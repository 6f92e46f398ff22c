// The operators' stats of a distributed run, one set per iteration, in the
// run directory next to metrics.csv (flushed row by row):
//   status.csv  iteration, collection_s, optimisation_s, projection_s,
//               publication_s, wall_s, ingest_per_second, live_actors,
//               late_batches, rejected_batches, projection_evaluations
//   actors.csv  iteration, actor_id, live, transitions, episodes,
//               transitions_per_second, idle_share, policy_version,
//               configuration_version, last_seen_s
// The same stats `remps monitor` shows live. Counts of batches are over the
// run; collection_s includes publication_s.

#ifndef REMPS_LEARNER_RUNNER_TRANSPORT_STATS_WRITER_H_
#define REMPS_LEARNER_RUNNER_TRANSPORT_STATS_WRITER_H_

#include <filesystem>
#include <fstream>

#include "common/base/status.h"
#include "learner/sampling/sampler.h"

namespace remps {

class TransportStatsWriter {
 public:
  // Creates (or, with `append`, continues) both files in `run_dir`.
  static Result<TransportStatsWriter> Open(const std::filesystem::path& run_dir,
                                           bool append);

  Status Write(const IterationStats& times, const TransportStats& stats);

 private:
  TransportStatsWriter(std::ofstream status, std::ofstream actors)
      : status_(std::move(status)), actors_(std::move(actors)) {}

  std::ofstream status_, actors_;
};

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_TRANSPORT_STATS_WRITER_H_
