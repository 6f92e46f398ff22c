// How many episodes the distributed sampler puts in the next work assignment.
// An assignment carries at most about `target_transitions` (one message large
// enough to amortise its cost); within that, an iteration is handed out in
// rounds over the live actors' workers (AssignmentRounds), so that no worker
// becomes the iteration's tail and the budget is not overshot by whole
// assignments. Which actor simulates which
// episode never changes the result (episodes are seeded by index and
// assembled in index order); sizing only moves time.

#ifndef REMPS_LEARNER_ASSIGNMENT_SIZING_H_
#define REMPS_LEARNER_ASSIGNMENT_SIZING_H_

#include <chrono>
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
  size_t live_workers = 1;  // rollout workers of the live actors
};

struct AssignmentSizing {
  size_t target_transitions = 2000;
  size_t max_episodes = 4096;
};

// Transitions per assignment to aim for: `cap`, or fewer where transitions of
// these dims would make a batch larger than `max_batch_bytes` on the wire (a
// batch larger than the transport's message is cut into fragments, each
// acknowledged on its own: a racing batch of 8000 transitions is 2.1 MB).
// Always ≥ 1.
size_t TransitionsPerAssignment(int state_dim, int action_dim,
                                size_t max_batch_bytes, size_t cap);

// The mean episode length: this iteration's if any episode came back, else
// the prior. Always ≥ 1.
double EstimatedEpisodeLength(const CollectionProgress& progress);

// Hands an iteration's new episodes out in rounds (factoring: Hummel,
// Schonberg and Flynn, 1992). A round is one assignment per live worker, each
// of an even share of half the work missing at the round's start. Every worker
// starts on an equal share; shares halve from round to round, so that the
// workers finish together whatever their speed; and some work stays
// unassigned until the last rounds, for actors that become reachable late (a
// restarted one). Handing everything out at once would leave them none; a
// share of what is still missing at each assignment (guided self-scheduling)
// gives the first worker of a round e times the last one's.
//
// Thread safety: one thread; one object per iteration.
class AssignmentRounds {
 public:
  // Episodes for the next new assignment: 0 when those received and pending
  // are expected to fill the budget; otherwise in [1, sizing.max_episodes],
  // at most what the budget still misses, and at most the target's worth.
  size_t Next(const CollectionProgress& progress,
              const AssignmentSizing& sizing);

 private:
  double share_ = 0;  // episodes per assignment in the current round
  size_t left_ = 0;   // assignments left in the current round
};

// How long an assignment may go unanswered before it is presumed lost (an
// actor restarted before its reader matched, a stuck actor): `floor`, or 4×
// the time the actor needs for the work it holds — `in_flight` assignments of
// about `transitions_each` — at the rate it reports, whichever is longer. An
// actor that has not reported a rate yet (≤ 0) gets the floor. The slack
// keeps slow simulators (an environment in another process steps at a few
// thousand steps per second) from being taken for stuck ones.
std::chrono::milliseconds AssignmentDeadline(size_t in_flight,
                                             size_t transitions_each,
                                             double transitions_per_second,
                                             std::chrono::milliseconds floor);

}  // namespace remps

#endif  // REMPS_LEARNER_ASSIGNMENT_SIZING_H_
