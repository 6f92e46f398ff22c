// How many episodes the distributed sampler puts in the next work assignment.
// An assignment should carry about `target_transitions` (one message large
// enough to amortise its cost), except near the end of an iteration, where
// the episodes still missing are spread over the live actors instead of
// overshooting the budget by whole assignments. Which actor simulates which
// episode never changes the result (episodes are seeded by index and
// assembled in index order); sizing only moves time.

#ifndef REMPS_LEARNER_ASSIGNMENT_SIZING_H_
#define REMPS_LEARNER_ASSIGNMENT_SIZING_H_

#include <cstddef>

namespace remps {

struct CollectionProgress {
  size_t budget = 0;                // transitions the iteration needs
  size_t received_transitions = 0;  // in accepted episodes so far
  size_t received_episodes = 0;
  size_t pending_episodes = 0;  // assigned, not yet received
  // Mean episode length to assume before any episode of this iteration came
  // back (the previous iteration's, or the longest possible at the start).
  double prior_episode_length = 1;
  size_t live_actors = 1;
};

struct AssignmentSizing {
  size_t target_transitions = 2000;
  size_t max_episodes = 4096;
};

// The mean episode length: this iteration's if any episode came back, else
// the prior. Always ≥ 1.
double EstimatedEpisodeLength(const CollectionProgress& progress);

// Episodes for the next new assignment: 0 when those received and pending are
// expected to fill the budget; otherwise in [1, sizing.max_episodes].
size_t NextAssignmentEpisodes(const CollectionProgress& progress,
                              const AssignmentSizing& sizing);

}  // namespace remps

#endif  // REMPS_LEARNER_ASSIGNMENT_SIZING_H_
