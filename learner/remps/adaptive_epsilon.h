// An adaptive KL bound for REMPS and REPS, as trust-region methods adapt
// their radius (not in the thesis, which fixes ε). After each step the bound
// compares what the step achieved with what it promised:
//
//   predicted_k = promise_k − r̄_k       (the promised mean reward per
//                                        transition, minus the sampled one)
//   realised_k  = r̄_{k+1} − r̄_k         (the next iteration's sampled mean
//                                        reward per transition, minus this
//                                        one's)
//   ρ = realised_k / predicted_k
//
// The promise is the dual's primal (the expected reward under the reweighted
// distribution, which the projection need not reach) or, with the projected
// prediction, the sample set's reward reweighted to the projected parameters
// (learner/remps/projected_reward.h), which they can keep.
//
// ρ < low_ratio (the step delivered little of its promise, or made things
// worse): ε ← max(min, shrink·ε). ρ > high_ratio: ε ← min(max, grow·ε).
// Otherwise, or when the dual promised nothing (predicted ≤ 0), ε stays.
// The bound in force is the KL the dual reaches, so metrics.csv's kl column
// shows it.

#ifndef REMPS_LEARNER_REMPS_ADAPTIVE_EPSILON_H_
#define REMPS_LEARNER_REMPS_ADAPTIVE_EPSILON_H_

#include <optional>

#include "common/base/status.h"

namespace remps {

struct AdaptiveEpsilonOptions {
  double min = 1e-4, max = 1e-1;
  double shrink = 0.5, grow = 1.5;
  double low_ratio = 0.25, high_ratio = 0.75;
  bool projected_prediction = false;  // false: the dual's primal
};

// Fails naming the first field out of its domain.
Status ValidateAdaptiveEpsilon(const AdaptiveEpsilonOptions& options);

class AdaptiveEpsilon {
 public:
  // Starts at `epsilon`, clamped into [min, max].
  AdaptiveEpsilon(const AdaptiveEpsilonOptions& options, double epsilon);

  // The bound for the step on samples whose mean reward per transition is
  // `reward_mean`: adapted from the last step's promise, if there was one.
  double Before(double reward_mean);
  // Records the step just taken: its promise (see above) and the mean reward
  // of the samples it was taken on.
  void After(double promise, double reward_mean);
  bool projected_prediction() const { return options_.projected_prediction; }

  double epsilon() const { return epsilon_; }

  // What a checkpoint keeps, so that a resumed run adapts exactly as one
  // that never stopped.
  struct State {
    double epsilon = 0;
    std::optional<double> last_primal, last_reward_mean;  // primal: the promise
  };
  State state() const;
  Status Restore(const State& state);

 private:
  AdaptiveEpsilonOptions options_;
  double epsilon_;
  std::optional<double> last_primal_, last_reward_mean_;
};

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_ADAPTIVE_EPSILON_H_
