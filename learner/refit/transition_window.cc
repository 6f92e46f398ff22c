#include "learner/refit/transition_window.h"

#include <algorithm>
#include <cstdio>
#include <string_view>

#include "common/base/number_list.h"
#include "common/record/recorded_dataset.h"
#include "common/record/transition_record.h"

namespace remps {

namespace fs = std::filesystem;

TransitionWindow::TransitionWindow(fs::path dir, uint64_t capacity,
                                   WindowShape shape)
    : dir_(std::move(dir)), capacity_(capacity), shape_(std::move(shape)) {}

fs::path TransitionWindow::RecordingPath(uint64_t iteration) const {
  char name[48];
  std::snprintf(name, sizeof name, "iteration-%06llu.rec",
                static_cast<unsigned long long>(iteration));
  return dir_ / name;
}

ModelDataset TransitionWindow::Empty() const {
  return ModelDataset{.state_dim = shape_.state_dim,
                      .action_dim = shape_.action_dim,
                      .configuration_dim = shape_.configuration_dim};
}

Status TransitionWindow::Add(uint64_t iteration, std::span<const double> omega,
                             const TransitionBatch& batch) {
  if (batch.size() == 0)
    return InvalidArgumentError("refit window: an iteration without samples");
  if (batch.state_dim() != shape_.state_dim ||
      batch.action_dim() != shape_.action_dim ||
      static_cast<int>(omega.size()) != shape_.configuration_dim) {
    return InvalidArgumentError(
        "refit window: the samples' dims differ from the model's");
  }
  std::error_code error;
  fs::create_directories(dir_, error);
  if (error) {
    return IoError("cannot create '" + dir_.string() + "': " + error.message());
  }
  const fs::path path = RecordingPath(iteration);
  fs::path temporary = path;
  temporary += ".tmp";
  record::RecordHeader header;
  header.set_environment(shape_.environment);
  header.set_state_dim(shape_.state_dim);
  header.set_action_dim(shape_.action_dim);
  header.set_configuration_dim(shape_.configuration_dim);
  header.set_description("iteration " + std::to_string(iteration) +
                         " of the run, for its model refits");
  REMPS_ASSIGN_OR_RETURN(auto writer,
                         TransitionRecordWriter::Create(temporary, header));
  REMPS_RETURN_IF_ERROR(writer.Append(omega, batch));
  REMPS_RETURN_IF_ERROR(writer.Close());
  fs::rename(temporary, path, error);
  if (error) {
    return IoError("cannot rename '" + temporary.string() + "' to '" +
                   path.string() + "': " + error.message());
  }
  Segment segment{iteration, Empty()};
  AppendBatch(batch, omega, segment.data);
  transitions_ += segment.data.size();
  segments_.push_back(std::move(segment));
  DropOverCapacity();
  return OkStatus();
}

void TransitionWindow::DropOverCapacity() {
  while (segments_.size() > 2 && transitions_ > capacity_) {
    transitions_ -= segments_.front().data.size();
    segments_.pop_front();
  }
}

Status TransitionWindow::Prune(std::span<const uint64_t> also_keep) {
  std::error_code error;
  if (!fs::is_directory(dir_, error)) return OkStatus();
  std::vector<uint64_t> kept = iterations();
  kept.insert(kept.end(), also_keep.begin(), also_keep.end());
  for (const auto& entry : fs::directory_iterator(dir_, error)) {
    const fs::path& path = entry.path();
    const std::string name = path.filename().string();
    constexpr std::string_view kPrefix = "iteration-", kSuffix = ".rec";
    if (!name.starts_with(kPrefix) || !name.ends_with(kSuffix)) continue;
    const auto iteration = ParseUnsigned(name.substr(
        kPrefix.size(), name.size() - kPrefix.size() - kSuffix.size()));
    if (!iteration ||
        std::find(kept.begin(), kept.end(), *iteration) != kept.end()) {
      continue;
    }
    fs::remove(path, error);
    if (error) {
      return IoError("cannot remove '" + path.string() +
                     "': " + error.message());
    }
  }
  return OkStatus();
}

Result<ModelDataset> TransitionWindow::ReadRecording(uint64_t iteration) const {
  const fs::path path = RecordingPath(iteration);
  REMPS_ASSIGN_OR_RETURN(LoadedRecordings loaded,
                         LoadRecordings({path.string()}));
  const ModelDataset& data = loaded.data;
  if (data.state_dim != shape_.state_dim ||
      data.action_dim != shape_.action_dim ||
      data.configuration_dim != shape_.configuration_dim) {
    return InvalidArgumentError("'" + path.string() +
                                "' holds transitions of other dims than "
                                "the model's");
  }
  return std::move(loaded.data);
}

Status TransitionWindow::Restore(std::span<const uint64_t> iterations) {
  std::deque<Segment> restored;
  size_t transitions = 0;
  for (uint64_t iteration : iterations) {
    REMPS_ASSIGN_OR_RETURN(ModelDataset data, ReadRecording(iteration));
    transitions += data.size();
    restored.push_back({iteration, std::move(data)});
  }
  segments_ = std::move(restored);
  transitions_ = transitions;
  return OkStatus();
}

std::vector<uint64_t> TransitionWindow::iterations() const {
  std::vector<uint64_t> out;
  for (const Segment& segment : segments_) out.push_back(segment.iteration);
  return out;
}

ModelDataset TransitionWindow::Older() const {
  ModelDataset out = Empty();
  for (size_t i = 0; i + 1 < segments_.size(); ++i)
    out.Extend(segments_[i].data);
  return out;
}

ModelDataset TransitionWindow::Newest() const {
  return segments_.empty() ? Empty() : segments_.back().data;
}

}  // namespace remps
