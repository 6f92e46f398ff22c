#include "common/record/recorded_dataset.h"

#include <algorithm>

namespace remps {

namespace fs = std::filesystem;

void AppendBatch(const TransitionBatch& batch, std::span<const double> omega,
                 ModelDataset& data) {
  const TransitionColumns c = batch.columns();
  data.states.insert(data.states.end(), c.states.begin(), c.states.end());
  data.actions.insert(data.actions.end(), c.actions.begin(), c.actions.end());
  data.next_states.insert(data.next_states.end(), c.next_states.begin(),
                          c.next_states.end());
  for (size_t i = 0; i < c.size; ++i)
    data.omegas.insert(data.omegas.end(), omega.begin(), omega.end());
}

Result<LoadedRecordings> LoadRecordings(
    const std::vector<std::string>& inputs) {
  LoadedRecordings loaded;
  for (const std::string& input : inputs) {
    std::error_code error;
    if (fs::is_directory(input, error)) {
      std::vector<fs::path> files;
      for (const auto& entry : fs::directory_iterator(input, error)) {
        if (entry.path().extension() == ".rec") files.push_back(entry.path());
      }
      std::sort(files.begin(), files.end());
      if (files.empty()) {
        return NotFoundError(input +
                             ": a directory without recordings (*.rec)");
      }
      loaded.files.insert(loaded.files.end(), files.begin(), files.end());
    } else {
      loaded.files.push_back(input);
    }
  }
  if (loaded.files.empty()) return InvalidArgumentError("no recordings given");
  ModelDataset& data = loaded.data;
  REMPS_RETURN_IF_ERROR(ForEachRecordedChunk(
      loaded.files,
      [&](const record::RecordHeader& header, const RecordedChunk& chunk) {
        if (data.state_dim == 0) {
          data.state_dim = static_cast<int>(header.state_dim());
          data.action_dim = static_cast<int>(header.action_dim());
          data.configuration_dim = static_cast<int>(header.configuration_dim());
          loaded.environment = header.environment();
        }
        AppendBatch(*chunk.batch, chunk.omega, data);
        return OkStatus();
      }));
  REMPS_RETURN_IF_ERROR(ValidateDataset(data));
  return loaded;
}

}  // namespace remps
