// A sample set prepared for the projections: the transitions of a
// TransitionBatch as double-precision rows (converted once, not at every
// objective evaluation), with the weights of the REMPS reweighting. States
// and actions are kept in both layouts: rows for the per-sample reference and
// the models' preparation, columns for the batched evaluation.

#ifndef REMPS_LEARNER_REMPS_SAMPLE_SET_H_
#define REMPS_LEARNER_REMPS_SAMPLE_SET_H_

#include <span>
#include <vector>

#include "common/base/status.h"
#include "common/math/sample_columns.h"
#include "common/rollout/transition_batch.h"

namespace remps {

class WeightedSamples {
 public:
  // Fails unless weights has one finite, non-negative entry per transition and
  // they sum to a positive number (they are normalised here).
  static Result<WeightedSamples> Create(const TransitionBatch& batch,
                                        std::span<const double> weights);
  // An empty set, to Assign() to.
  WeightedSamples() = default;
  // As Create(), into this set's storage, which a learner reuses from one
  // iteration to the next instead of faulting in fresh pages each time. On
  // failure the set is left empty.
  Status Assign(const TransitionBatch& batch, std::span<const double> weights);

  size_t size() const { return weights_.size(); }
  int state_dim() const { return state_dim_; }
  int action_dim() const { return action_dim_; }
  std::span<const double> state(size_t i) const {
    return {states_.data() + i * state_dim_, static_cast<size_t>(state_dim_)};
  }
  std::span<const double> action(size_t i) const {
    return {actions_.data() + i * action_dim_,
            static_cast<size_t>(action_dim_)};
  }
  std::span<const double> next_state(size_t i) const {
    return {next_states_.data() + i * state_dim_,
            static_cast<size_t>(state_dim_)};
  }
  double weight(size_t i) const { return weights_[i]; }
  // The same transitions, each weighted 1/size().
  WeightedSamples WithUniformWeights() const;
  // Row-major size() × state_dim() arrays.
  std::span<const double> states() const { return states_; }
  std::span<const double> next_states() const { return next_states_; }
  // Samples first … first + n − 1 in structure-of-arrays layout, for the
  // batched evaluation: component k of sample i at k · size() + i.
  SampleColumns StateColumns(size_t first, size_t n) const {
    return {state_columns_.data() + first, n, size(), state_dim_};
  }
  SampleColumns ActionColumns(size_t first, size_t n) const {
    return {action_columns_.data() + first, n, size(), action_dim_};
  }

 private:
  int state_dim_ = 0, action_dim_ = 0;
  AlignedVector states_, actions_, next_states_, weights_;
  AlignedVector state_columns_, action_columns_;
};

}  // namespace remps

#endif  // REMPS_LEARNER_REMPS_SAMPLE_SET_H_
