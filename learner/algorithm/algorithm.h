// The learner's algorithm seam: one iteration maps (samples, θ, ω) to the next
// (θ, ω) with diagnostics. REMPS and every baseline implement it, and the
// iteration loop (learner/runner.h) cannot tell them apart. Nothing here knows
// about transport.
//
// Algorithms that need a known finite model instead of samples (exact REMPS,
// SPMI) report uses_samples() == false and ignore `samples`.

#ifndef REMPS_LEARNER_ALGORITHM_ALGORITHM_H_
#define REMPS_LEARNER_ALGORITHM_ALGORITHM_H_

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "checkpoint.pb.h"
#include "common/base/status.h"
#include "common/rollout/transition_batch.h"

namespace remps {

struct IterationContext {
  const TransitionBatch* samples = nullptr;
  std::span<const double> theta;
  std::span<const double> omega;
  uint64_t iteration = 0;
};

struct IterationResult {
  std::vector<double> theta;
  std::vector<double> omega;
  // REMPS/REPS diagnostics; NaN where an algorithm has no such quantity.
  double primal = NAN;
  double eta = NAN;
  double kl = NAN;
  double ess = NAN;
  double optimisation_s = 0;  // dual (or gradient estimate)
  double projection_s = 0;    // projection (or parameter update)
  // Objective evaluations of the projection (0 where there is none).
  int projection_evaluations = 0;
  std::string description;
};

class Algorithm {
 public:
  virtual ~Algorithm() = default;

  virtual std::string name() const = 0;
  virtual bool uses_samples() const { return true; }

  // One iteration. Errors leave the algorithm's state unchanged.
  virtual Result<IterationResult> Step(const IterationContext& context) = 0;

  // State carried between iterations (Adam moments, the dual's warm start), for
  // checkpoints: a resumed run continues exactly.
  virtual void SaveState(state::Checkpoint& checkpoint) const = 0;
  virtual Status RestoreState(const state::Checkpoint& checkpoint) = 0;
};

}  // namespace remps

#endif  // REMPS_LEARNER_ALGORITHM_ALGORITHM_H_
