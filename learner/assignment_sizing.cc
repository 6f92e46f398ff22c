#include "learner/assignment_sizing.h"

#include <algorithm>
#include <cmath>

namespace remps {

double EstimatedEpisodeLength(const CollectionProgress& p) {
  const double length =
      p.received_episodes > 0
          ? static_cast<double>(p.received_transitions) / p.received_episodes
          : p.prior_episode_length;
  return std::max(length, 1.0);
}

size_t NextAssignmentEpisodes(const CollectionProgress& p,
                              const AssignmentSizing& sizing) {
  const double length = EstimatedEpisodeLength(p);
  const double missing = static_cast<double>(p.budget) -
                         static_cast<double>(p.received_transitions) -
                         static_cast<double>(p.pending_episodes) * length;
  if (missing <= 0) return 0;
  const double full =
      std::max(1.0, std::floor(sizing.target_transitions / length));
  const double share =
      std::ceil(missing / length / std::max<size_t>(p.live_actors, 1));
  const double episodes = std::clamp(std::min(full, share), 1.0,
                                     static_cast<double>(sizing.max_episodes));
  return static_cast<size_t>(episodes);
}

}  // namespace remps
