// The distributed sampler's book of one iteration: which episodes are assigned
// to which actor, which came back and where their transitions are, and how
// many transitions the complete prefix of episodes 0, 1, … holds — the part of
// the sample set that is final. Dense by episode index, so that the learner's
// ingest loop does O(1) work per episode and per assignment, whatever the
// iteration's size. Transport-free.

#ifndef REMPS_LEARNER_EPISODE_LEDGER_H_
#define REMPS_LEARNER_EPISODE_LEDGER_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace remps {

class EpisodeLedger {
 public:
  // Where a received episode's transitions are: message index, first
  // transition, count.
  struct Slice {
    size_t message = 0, begin = 0, length = 0;
  };

  // Records assignment `sequence` of `episodes` to `actor`; the episodes are
  // now that actor's (an earlier owner's late copies no longer count).
  void Assign(uint64_t sequence, uint32_t actor,
              const std::vector<uint64_t>& episodes);

  bool IsAssignedTo(uint64_t episode, uint32_t actor) const;
  bool received(uint64_t episode) const {
    return episode < received_.size() && received_[episode];
  }

  // Records `episode` as received; false (and nothing changes) if it already
  // was.
  bool Receive(uint64_t episode, const Slice& slice);

  // Withdraws the unfinished assignments of `actor` and returns their
  // episodes that did not come back (for others to redo). The actor keeps
  // them until they are assigned again.
  std::vector<uint64_t> Withdraw(uint32_t actor);

  // Withdraws unfinished assignment `sequence` alone (a lost or stuck one) and
  // returns its episodes that did not come back; nothing if it is finished.
  std::vector<uint64_t> WithdrawAssignment(uint64_t sequence);

  // The unfinished assignments: (sequence, actor), by sequence.
  std::vector<std::pair<uint64_t, uint32_t>> Outstanding() const;

  // Unfinished assignments of `actor`.
  int InFlight(uint32_t actor) const;
  // Actors with unfinished assignments.
  std::vector<uint32_t> ActorsWithWork() const;

  // Episodes 0 … prefix_episodes() − 1 all came back; they hold
  // prefix_transitions() transitions.
  size_t prefix_episodes() const { return prefix_end_; }
  size_t prefix_transitions() const { return prefix_transitions_; }
  size_t received_transitions() const { return received_transitions_; }
  size_t received_episodes() const { return received_episodes_; }
  // Episodes assigned and not yet received.
  size_t pending_episodes() const { return pending_episodes_; }
  // Precondition: `episode` was received.
  const Slice& slice(uint64_t episode) const { return slices_[episode]; }

 private:
  static constexpr uint32_t kNoOwner = UINT32_MAX;
  static constexpr uint64_t kNoAssignment = UINT64_MAX;

  struct Assignment {
    uint32_t actor;
    std::vector<uint64_t> episodes;
    size_t remaining;  // episodes not yet received
  };

  void Grow(uint64_t episode);

  std::map<uint64_t, Assignment> outstanding_;  // by sequence; a handful
  std::vector<uint32_t> owner_;                 // per episode
  std::vector<uint64_t> assignment_;            // per episode: sequence
  std::vector<uint8_t> received_;
  std::vector<Slice> slices_;
  size_t prefix_end_ = 0, prefix_transitions_ = 0;
  size_t received_transitions_ = 0, received_episodes_ = 0;
  size_t pending_episodes_ = 0;
};

}  // namespace remps

#endif  // REMPS_LEARNER_EPISODE_LEDGER_H_
