#include "common/rollout/transition_batch.h"

#include <algorithm>

namespace remps {

TransitionBatch::TransitionBatch(int state_dim, int action_dim, size_t capacity)
    : state_dim_(state_dim),
      action_dim_(action_dim),
      capacity_(capacity),
      states_(capacity * state_dim),
      actions_(capacity * action_dim),
      next_states_(capacity * state_dim),
      rewards_(capacity),
      log_probs_(capacity),
      done_(capacity),
      episode_ids_(capacity) {
  REMPS_CHECK(state_dim > 0 && action_dim > 0);
}

std::optional<TransitionBatch> TransitionBatch::FromColumns(int state_dim,
                                                            int action_dim,
                                                            OwnedColumns c) {
  const size_t n = c.rewards.size();
  if (state_dim <= 0 || action_dim <= 0 || n == 0 ||
      c.states.size() != n * state_dim ||
      c.next_states.size() != n * state_dim ||
      c.actions.size() != n * action_dim || c.log_probs.size() != n ||
      c.done.size() != n || c.episode_ids.size() != n) {
    return std::nullopt;
  }
  TransitionBatch batch(state_dim, action_dim, 0);
  batch.capacity_ = batch.size_ = n;
  batch.states_ = std::move(c.states);
  batch.actions_ = std::move(c.actions);
  batch.next_states_ = std::move(c.next_states);
  batch.rewards_ = std::move(c.rewards);
  batch.log_probs_ = std::move(c.log_probs);
  batch.done_ = std::move(c.done);
  batch.episode_ids_ = std::move(c.episode_ids);
  return batch;
}

TransitionBatch::OwnedColumns TransitionBatch::ReleaseColumns() && {
  OwnedColumns c{.states = std::move(states_),
                 .actions = std::move(actions_),
                 .next_states = std::move(next_states_),
                 .rewards = std::move(rewards_),
                 .log_probs = std::move(log_probs_),
                 .done = std::move(done_),
                 .episode_ids = std::move(episode_ids_)};
  capacity_ = size_ = 0;  // the moved-from columns are empty
  return c;
}

void TransitionBatch::AppendColumns(const TransitionColumns& c) {
  const size_t n = c.size, sd = state_dim_, ad = action_dim_;
  REMPS_CHECK(size_ + n <= capacity_);
  REMPS_CHECK(c.states.size() == n * sd && c.next_states.size() == n * sd &&
              c.actions.size() == n * ad && c.rewards.size() == n &&
              c.log_probs.size() == n && c.done.size() == n &&
              c.episode_ids.size() == n);
  std::copy(c.states.begin(), c.states.end(), states_.begin() + size_ * sd);
  std::copy(c.next_states.begin(), c.next_states.end(),
            next_states_.begin() + size_ * sd);
  std::copy(c.actions.begin(), c.actions.end(), actions_.begin() + size_ * ad);
  std::copy(c.rewards.begin(), c.rewards.end(), rewards_.begin() + size_);
  std::copy(c.log_probs.begin(), c.log_probs.end(), log_probs_.begin() + size_);
  std::copy(c.done.begin(), c.done.end(), done_.begin() + size_);
  std::copy(c.episode_ids.begin(), c.episode_ids.end(),
            episode_ids_.begin() + size_);
  size_ += n;
}

void TransitionBatch::AppendRange(const TransitionBatch& from, size_t begin,
                                  size_t count) {
  REMPS_CHECK(from.state_dim_ == state_dim_ && from.action_dim_ == action_dim_);
  REMPS_CHECK(begin + count <= from.size_);
  const TransitionColumns all = from.columns();
  const size_t sd = state_dim_, ad = action_dim_;
  AppendColumns({.size = count,
                 .states = all.states.subspan(begin * sd, count * sd),
                 .actions = all.actions.subspan(begin * ad, count * ad),
                 .next_states = all.next_states.subspan(begin * sd, count * sd),
                 .rewards = all.rewards.subspan(begin, count),
                 .log_probs = all.log_probs.subspan(begin, count),
                 .done = all.done.subspan(begin, count),
                 .episode_ids = all.episode_ids.subspan(begin, count)});
}

TransitionColumns TransitionBatch::columns() const {
  const size_t n = size_, sd = state_dim_, ad = action_dim_;
  return {.size = n,
          .states = {states_.data(), n * sd},
          .actions = {actions_.data(), n * ad},
          .next_states = {next_states_.data(), n * sd},
          .rewards = {rewards_.data(), n},
          .log_probs = {log_probs_.data(), n},
          .done = {done_.data(), n},
          .episode_ids = {episode_ids_.data(), n}};
}

}  // namespace remps
