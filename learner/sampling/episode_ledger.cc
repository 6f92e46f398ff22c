#include "learner/sampling/episode_ledger.h"

#include <algorithm>

namespace remps {

void EpisodeLedger::Grow(uint64_t episode) {
  if (episode < owner_.size()) return;
  const size_t size = static_cast<size_t>(episode) + 1;
  owner_.resize(size, kNoOwner);
  assignment_.resize(size, kNoAssignment);
  received_.resize(size, 0);
  slices_.resize(size);
}

void EpisodeLedger::Assign(uint64_t sequence, uint32_t actor,
                           const std::vector<uint64_t>& episodes) {
  Assignment assignment{.actor = actor, .episodes = episodes, .remaining = 0};
  for (uint64_t e : episodes) {
    Grow(e);
    owner_[e] = actor;
    assignment_[e] = sequence;
    if (!received_[e]) ++assignment.remaining;
  }
  pending_episodes_ += assignment.remaining;
  if (assignment.remaining > 0) outstanding_[sequence] = std::move(assignment);
}

bool EpisodeLedger::IsAssignedTo(uint64_t episode, uint32_t actor) const {
  return episode < owner_.size() && owner_[episode] == actor;
}

bool EpisodeLedger::Receive(uint64_t episode, const Slice& slice) {
  if (episode >= received_.size() || received_[episode]) return false;
  received_[episode] = 1;
  slices_[episode] = slice;
  received_transitions_ += slice.length;
  ++received_episodes_;
  const auto it = outstanding_.find(assignment_[episode]);
  if (it != outstanding_.end()) {
    --pending_episodes_;
    if (--it->second.remaining == 0) outstanding_.erase(it);
  }
  while (prefix_end_ < received_.size() && received_[prefix_end_])
    prefix_transitions_ += slices_[prefix_end_++].length;
  return true;
}

std::vector<uint64_t> EpisodeLedger::Withdraw(uint32_t actor) {
  std::vector<uint64_t> missing;
  for (auto it = outstanding_.begin(); it != outstanding_.end();) {
    if (it->second.actor != actor) {
      ++it;
      continue;
    }
    // The owner stays until the episodes are assigned again: a late but
    // alive actor's batch is still taken until then.
    for (uint64_t e : it->second.episodes) {
      if (!received_[e]) missing.push_back(e);
    }
    pending_episodes_ -= it->second.remaining;
    it = outstanding_.erase(it);
  }
  return missing;
}

std::vector<uint64_t> EpisodeLedger::WithdrawAssignment(uint64_t sequence) {
  std::vector<uint64_t> missing;
  const auto it = outstanding_.find(sequence);
  if (it == outstanding_.end()) return missing;
  for (uint64_t e : it->second.episodes) {
    if (!received_[e]) missing.push_back(e);
  }
  pending_episodes_ -= it->second.remaining;
  outstanding_.erase(it);
  return missing;
}

std::vector<std::pair<uint64_t, uint32_t>> EpisodeLedger::Outstanding() const {
  std::vector<std::pair<uint64_t, uint32_t>> out;
  for (const auto& [sequence, a] : outstanding_)
    out.emplace_back(sequence, a.actor);
  return out;
}

int EpisodeLedger::InFlight(uint32_t actor) const {
  int count = 0;
  for (const auto& [sequence, a] : outstanding_) count += a.actor == actor;
  return count;
}

std::vector<uint32_t> EpisodeLedger::ActorsWithWork() const {
  std::vector<uint32_t> actors;
  for (const auto& [sequence, a] : outstanding_) actors.push_back(a.actor);
  std::sort(actors.begin(), actors.end());
  actors.erase(std::unique(actors.begin(), actors.end()), actors.end());
  return actors;
}

}  // namespace remps
