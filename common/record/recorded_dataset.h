// Recordings read back as a model-fitting data set: what `remps fit` and
// `remps evaluate` read, and what an online refit adds to its recent window.

#ifndef REMPS_COMMON_RECORD_RECORDED_DATASET_H_
#define REMPS_COMMON_RECORD_RECORDED_DATASET_H_

#include <filesystem>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/model/model_fitting.h"
#include "common/record/transition_record.h"

namespace remps {

struct LoadedRecordings {
  ModelDataset data;
  std::string environment;
  std::vector<std::filesystem::path> files;
};

// Reads the recordings named by `inputs`: files, or directories whose *.rec
// files are read in name order. Fails if there are none, on any unreadable,
// truncated or mismatched file, naming it.
Result<LoadedRecordings> LoadRecordings(const std::vector<std::string>& inputs);

// Appends the transitions of `batch`, drawn under `omega`, to `data` (whose
// dims must match: set them first on an empty set).
void AppendBatch(const TransitionBatch& batch, std::span<const double> omega,
                 ModelDataset& data);

}  // namespace remps

#endif  // REMPS_COMMON_RECORD_RECORDED_DATASET_H_
