#include "learner/runner/checkpoint_io.h"

#include <google/protobuf/util/message_differencer.h>

#include <fstream>

#include "common/base/checksummed_file.h"

namespace remps {
namespace {

constexpr char kCheckpointMagic[] = "REMPSCKP";

}  // namespace

Status WriteCheckpoint(const std::filesystem::path& path,
                       const state::Checkpoint& checkpoint) {
  std::string bytes;
  if (!checkpoint.SerializeToString(&bytes)) {
    return MakeError(ErrorCode::kInternal, "cannot serialise the checkpoint");
  }
  return WriteChecksummedFile(path, kCheckpointMagic, bytes);
}

Result<state::Checkpoint> ReadCheckpoint(const std::filesystem::path& path) {
  REMPS_ASSIGN_OR_RETURN(
      const std::string bytes,
      ReadChecksummedFile(path, kCheckpointMagic, "checkpoint"));
  state::Checkpoint checkpoint;
  if (!checkpoint.ParseFromString(bytes)) {
    return InvalidArgumentError("checkpoint '" + path.string() +
                                "' passes its checksum but does not parse");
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
