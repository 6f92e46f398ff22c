#include "learner/runner/checkpoint_io.h"

#include <google/protobuf/util/message_differencer.h>

#include <fstream>

#include "common/base/file_io.h"

namespace remps {

Status WriteCheckpoint(const std::filesystem::path& path,
                       const state::Checkpoint& checkpoint) {
  std::string bytes;
  if (!checkpoint.SerializeToString(&bytes)) {
    return MakeError(ErrorCode::kInternal, "cannot serialise the checkpoint");
  }
  return WriteFileAtomically(path, bytes);
}

Result<state::Checkpoint> ReadCheckpoint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return NotFoundError("no checkpoint '" + path.string() +
                         "' to resume from");
  state::Checkpoint checkpoint;
  if (!checkpoint.ParseFromIstream(&in)) {
    return InvalidArgumentError("checkpoint '" + path.string() +
                                "' is corrupt");
  }
  return checkpoint;
}

Status CheckResumable(const config::ExperimentConfig& checkpointed,
                      const config::ExperimentConfig& requested) {
  config::ExperimentConfig a = checkpointed, b = requested;
  a.clear_iterations();
  b.clear_iterations();
  google::protobuf::util::MessageDifferencer differencer;
  std::string report;
  differencer.ReportDifferencesToString(&report);
  if (!differencer.Compare(a, b)) {
    return FailedPreconditionError(
        "the config differs from the checkpointed run's in more than "
        "`iterations`: " +
        report);
  }
  return OkStatus();
}

}  // namespace remps
