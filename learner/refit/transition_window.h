// The window of recent iterations' transitions an online refit trains on: the
// newest whole iterations up to a capacity in transitions (never fewer than
// the newest two). Each iteration is also written as a recording
// (common/record, DIR/iteration-<k>.rec, atomically), so a resumed run
// rebuilds the same window from the iterations its checkpoint names.
//
// Usage per iteration k: Add(k, ω, batch), write the checkpoint with
// iterations(), then Prune() to delete the recordings that fell out (except
// those a refit still running was given).

#ifndef REMPS_LEARNER_REFIT_TRANSITION_WINDOW_H_
#define REMPS_LEARNER_REFIT_TRANSITION_WINDOW_H_

#include <cstdint>
#include <deque>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "common/base/status.h"
#include "common/model/model_fitting.h"
#include "common/rollout/transition_batch.h"

namespace remps {

struct WindowShape {
  std::string environment;
  int state_dim = 0, action_dim = 0, configuration_dim = 0;
};

class TransitionWindow {
 public:
  TransitionWindow(std::filesystem::path dir, uint64_t capacity,
                   WindowShape shape);

  // Adds iteration k's transitions, drawn under `omega`, and writes their
  // recording. Fails on an empty batch, dims that differ from the shape's, or
  // an unwritable directory; the window is unchanged then.
  Status Add(uint64_t iteration, std::span<const double> omega,
             const TransitionBatch& batch);
  // Deletes the recordings of iterations neither in the window nor in
  // `also_keep`.
  Status Prune(std::span<const uint64_t> also_keep);
  // Iteration k's transitions, read back from its recording. Fails, naming
  // the file, if it is missing, damaged or of other dims.
  Result<ModelDataset> ReadRecording(uint64_t iteration) const;
  // Replaces the window with the named iterations' recordings; fails as
  // ReadRecording() does.
  Status Restore(std::span<const uint64_t> iterations);

  std::vector<uint64_t> iterations() const;
  size_t transitions() const { return transitions_; }
  bool empty() const { return segments_.empty(); }
  // Every iteration but the newest, and the newest alone.
  ModelDataset Older() const;
  ModelDataset Newest() const;

  std::filesystem::path RecordingPath(uint64_t iteration) const;

 private:
  struct Segment {
    uint64_t iteration;
    ModelDataset data;
  };
  void DropOverCapacity();
  ModelDataset Empty() const;

  std::filesystem::path dir_;
  uint64_t capacity_;
  WindowShape shape_;
  std::deque<Segment> segments_;
  size_t transitions_ = 0;
};

}  // namespace remps

#endif  // REMPS_LEARNER_REFIT_TRANSITION_WINDOW_H_
