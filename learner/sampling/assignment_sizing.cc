#include "learner/sampling/assignment_sizing.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace remps {

size_t TransitionsPerAssignment(int state_dim, int action_dim,
                                size_t max_batch_bytes, size_t cap) {
  // s, s', a, reward and log-probability as floats, the done flag, the id.
  const size_t bytes =
      sizeof(float) * (2 * static_cast<size_t>(std::max(state_dim, 0)) +
                       static_cast<size_t>(std::max(action_dim, 0)) + 2) +
      sizeof(uint8_t) + sizeof(uint64_t);
  return std::clamp<size_t>(max_batch_bytes / bytes, 1,
                            std::max<size_t>(cap, 1));
}

double EstimatedEpisodeLength(const CollectionProgress& p) {
  const double length =
      p.received_episodes > 0
          ? static_cast<double>(p.received_transitions) / p.received_episodes
          : p.prior_episode_length;
  return std::max(length, 1.0);
}

size_t AssignmentRounds::Next(const CollectionProgress& p,
                              const AssignmentSizing& sizing) {
  const double length = EstimatedEpisodeLength(p);
  const double missing = (static_cast<double>(p.budget) -
                          static_cast<double>(p.received_transitions) -
                          static_cast<double>(p.pending_episodes) * length) /
                         length;  // episodes
  if (missing <= 0) return 0;
  const size_t workers = std::max<size_t>(p.live_workers, 1);
  // A new round when this one is over, or when workers were lost (its
  // shares were sized for more of them).
  if (left_ == 0 || left_ > workers) {
    share_ = missing / (2.0 * static_cast<double>(workers));
    left_ = workers;
  }
  --left_;
  const double full =
      std::max(1.0, std::floor(sizing.target_transitions / length));
  const double episodes =
      std::clamp(std::min({full, std::ceil(share_), std::ceil(missing)}), 1.0,
                 static_cast<double>(sizing.max_episodes));
  return static_cast<size_t>(episodes);
}

std::chrono::milliseconds AssignmentDeadline(size_t in_flight,
                                             size_t transitions_each,
                                             double transitions_per_second,
                                             std::chrono::milliseconds floor) {
  if (!(transitions_per_second > 0)) return floor;
  const double needed_ms = 4e3 * static_cast<double>(in_flight) *
                           static_cast<double>(transitions_each) /
                           transitions_per_second;
  // Capped at a day, so that a nonsensical rate cannot overflow the count.
  return std::max(floor, std::chrono::milliseconds(static_cast<int64_t>(
                             std::min(needed_ms, 86'400'000.0))));
}

}  // namespace remps
