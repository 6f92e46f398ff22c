// The actor's recording mode: collecting a data set for model fitting
// (thesis §5.2: "we collect data with a fixed random policy before
// training"). Whole episodes are simulated under the config's policy at its
// initial parameters — the uniform policy for the zero-initialised softmax —
// each under a configuration drawn uniformly from a box, and written to a
// transition recording (common/record), one chunk per episode.
//
// Transport-free; `remps-actor --record` runs it, and `remps collect` starts
// several such actors side by side, each with its own seed stream and file.

#ifndef REMPS_ACTOR_RECORDING_H_
#define REMPS_ACTOR_RECORDING_H_

#include <cstdint>
#include <filesystem>
#include <functional>
#include <vector>

#include "common/base/status.h"
#include "experiment.pb.h"

namespace remps {

struct RecordingOptions {
  std::filesystem::path out;
  uint64_t transitions = 100'000;  // at least this many, in whole episodes
  uint64_t seed = 1;
  uint32_t actor_id = 0;  // one seed stream per actor
  // Bounds of the configurations drawn; empty: the configuration space's.
  // Must lie inside it.
  std::vector<double> omega_low, omega_high;
  // Called every ~10% of the way and at the end.
  std::function<void(uint64_t transitions, uint64_t episodes)> progress;
  // Asked before each episode; true stops the recording with kUnavailable and
  // a file without its footer (a shutdown request, in remps-actor).
  std::function<bool()> cancelled;
};

struct RecordingStats {
  uint64_t transitions = 0, episodes = 0;
};

// Fails on a config that does not build, bounds outside the configuration
// space, zero transitions or a file that cannot be written whole (a full
// disk: the partial file is removed, and the message says so). A cancelled
// recording keeps its file without the footer, so no reader takes it for
// complete.
Result<RecordingStats> RecordTransitions(const config::ExperimentConfig& config,
                                         const RecordingOptions& options);

// Parses "LO:HI" (one value each, for every dimension) or "LO1,LO2:HI1,HI2".
Status ParseOmegaRange(const std::string& text, std::vector<double>& low,
                       std::vector<double>& high);

}  // namespace remps

#endif  // REMPS_ACTOR_RECORDING_H_
