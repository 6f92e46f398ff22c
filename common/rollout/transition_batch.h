// A pre-allocated block of transitions (s, a, s', r, done, episode id, log
// μ(a|s)): the in-memory twin of the wire's TransitionBatch. Storage is
// allocated once, at construction, for `capacity` transitions; Append() writes
// in place and never allocates, which keeps the rollout hot path
// allocation-free.
//
// Values are stored as float, exactly as they travel on the wire, so an
// in-process run and a run over DDS see bit-identical samples.

#ifndef REMPS_COMMON_ROLLOUT_TRANSITION_BATCH_H_
#define REMPS_COMMON_ROLLOUT_TRANSITION_BATCH_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "common/base/check.h"

namespace remps {

// The wire's `done` flag: a StepKind (common/cmdp/conf_mdp.h) or a budget cut.
enum class DoneFlag : uint8_t {
  kRunning = 0,
  kTerminal = 1,
  kTimeLimit = 2,
  kBudgetCut = 3,  // the episode was cut because the sample budget was reached
};

// Read-only views of `size` transitions, column by column; states and actions
// are row-major (transition i's state is states[i * state_dim, ...)).
struct TransitionColumns {
  size_t size = 0;
  std::span<const float> states, actions, next_states, rewards, log_probs;
  std::span<const uint8_t> done;
  std::span<const uint64_t> episode_ids;
};

class TransitionBatch {
 public:
  TransitionBatch(int state_dim, int action_dim, size_t capacity);

  // Owned column storage, moved in whole by FromColumns.
  struct OwnedColumns {
    std::vector<float> states, actions, next_states, rewards, log_probs;
    std::vector<uint8_t> done;
    std::vector<uint64_t> episode_ids;
  };
  // A full batch that takes over `columns` without copying them. Fails (an
  // empty optional) unless every column has the length its first-dimension
  // count implies (n = rewards.size(), n > 0).
  static std::optional<TransitionBatch> FromColumns(int state_dim,
                                                    int action_dim,
                                                    OwnedColumns columns);
  // Gives up the column storage (each column keeps its length: capacity
  // times the dims) so that it can be reused; the batch is left empty, with
  // capacity 0.
  OwnedColumns ReleaseColumns() &&;

  int state_dim() const { return state_dim_; }
  int action_dim() const { return action_dim_; }
  size_t capacity() const { return capacity_; }
  size_t size() const { return size_; }
  bool full() const { return size_ == capacity_; }
  void Clear() { size_ = 0; }
  // Drops the transitions from index `size` on. Precondition: size <= size().
  void Truncate(size_t size) {
    REMPS_DCHECK(size <= size_);
    size_ = size;
  }

  // Appends one transition. Preconditions: !full(); span sizes match the dims.
  void Append(std::span<const double> s, std::span<const double> a,
              std::span<const double> s_next, double reward, DoneFlag done,
              uint64_t episode_id, double behaviour_log_prob) {
    REMPS_DCHECK(!full());
    const size_t i = size_++;
    for (int k = 0; k < state_dim_; ++k) {
      states_[i * state_dim_ + k] = static_cast<float>(s[k]);
      next_states_[i * state_dim_ + k] = static_cast<float>(s_next[k]);
    }
    for (int k = 0; k < action_dim_; ++k) {
      actions_[i * action_dim_ + k] = static_cast<float>(a[k]);
    }
    rewards_[i] = static_cast<float>(reward);
    done_[i] = static_cast<uint8_t>(done);
    episode_ids_[i] = episode_id;
    log_probs_[i] = static_cast<float>(behaviour_log_prob);
  }

  // Appends `columns.size` transitions at once (one copy per column).
  // Preconditions: they fit; every span has the length the dims imply.
  void AppendColumns(const TransitionColumns& columns);

  // Appends transitions [begin, begin + count) of `from`, which has the same
  // dims. Precondition: they fit.
  void AppendRange(const TransitionBatch& from, size_t begin, size_t count);

  // The stored transitions, column by column.
  TransitionColumns columns() const;

  // Marks the last transition as cut by the budget (its episode did not
  // finish).
  void MarkLastAsBudgetCut() {
    REMPS_DCHECK(size_ > 0);
    done_[size_ - 1] = static_cast<uint8_t>(DoneFlag::kBudgetCut);
  }

  std::span<const float> state(size_t i) const {
    return {states_.data() + i * state_dim_, static_cast<size_t>(state_dim_)};
  }
  std::span<const float> action(size_t i) const {
    return {actions_.data() + i * action_dim_,
            static_cast<size_t>(action_dim_)};
  }
  std::span<const float> next_state(size_t i) const {
    return {next_states_.data() + i * state_dim_,
            static_cast<size_t>(state_dim_)};
  }
  float reward(size_t i) const { return rewards_[i]; }
  DoneFlag done(size_t i) const { return static_cast<DoneFlag>(done_[i]); }
  uint64_t episode_id(size_t i) const { return episode_ids_[i]; }
  float behaviour_log_prob(size_t i) const { return log_probs_[i]; }

 private:
  int state_dim_;
  int action_dim_;
  size_t capacity_;
  size_t size_ = 0;
  std::vector<float> states_, actions_, next_states_, rewards_, log_probs_;
  std::vector<uint8_t> done_;
  std::vector<uint64_t> episode_ids_;
};

}  // namespace remps

#endif  // REMPS_COMMON_ROLLOUT_TRANSITION_BATCH_H_
