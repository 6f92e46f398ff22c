// Learner checkpoints (idl/checkpoint.proto) on disk: written atomically — to a
// temporary file, flushed, then renamed over the old one — so that a crash at
// any point leaves either the previous checkpoint or the new one, never a torn
// file.

#ifndef REMPS_LEARNER_RUNNER_CHECKPOINT_IO_H_
#define REMPS_LEARNER_RUNNER_CHECKPOINT_IO_H_

#include <filesystem>

#include "checkpoint.pb.h"
#include "common/base/status.h"

namespace remps {

Status WriteCheckpoint(const std::filesystem::path& path,
                       const state::Checkpoint& checkpoint);

// Fails naming the file if it is missing or does not parse.
Result<state::Checkpoint> ReadCheckpoint(const std::filesystem::path& path);

// Resuming is allowed when the configs agree in everything but the number of
// iterations (a resumed run may be extended); the error names the difference.
Status CheckResumable(const config::ExperimentConfig& checkpointed,
                      const config::ExperimentConfig& requested);

}  // namespace remps

#endif  // REMPS_LEARNER_RUNNER_CHECKPOINT_IO_H_
