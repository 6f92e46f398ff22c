#include "learner/sampling/assignment_sizing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace remps {
namespace {

TEST(AssignmentSizingTest, SlowActorsGetLongerDeadlinesThanTheFloor) {
  using std::chrono::milliseconds;
  const milliseconds floor(5000);
  // Fast in-process actor: 4 × 8000 at 5 M/s is milliseconds; the floor holds.
  EXPECT_EQ(AssignmentDeadline(4, 8000, 5e6, floor), floor);
  // 3 assignments of 8000 at 2000 steps/s: 12 s of work, 4× slack.
  EXPECT_EQ(AssignmentDeadline(3, 8000, 2000, floor), milliseconds(48000));
  // No rate reported yet, or nonsense: the floor.
  EXPECT_EQ(AssignmentDeadline(3, 8000, 0, floor), floor);
  EXPECT_EQ(AssignmentDeadline(3, 8000, -1, floor), floor);
  EXPECT_EQ(AssignmentDeadline(3, 8000, std::nan(""), floor), floor);
  // A vanishing rate is capped (a day), not an overflow.
  EXPECT_EQ(AssignmentDeadline(4, 8000, 1e-300, floor),
            milliseconds(86'400'000));
}

TEST(AssignmentSizingTest, BatchesStayWithinOneMessage) {
  // Cart-pole (4-D state, 1-D action): 53 bytes a transition; 512 KiB hold
  // 9892, so the cap decides.
  EXPECT_EQ(TransitionsPerAssignment(4, 1, 512 * 1024, 8000), 8000u);
  // Racing (29-D state, 2-D action): 257 bytes; 512 KiB hold 2040.
  EXPECT_EQ(TransitionsPerAssignment(29, 2, 512 * 1024, 8000), 2040u);
  // Never 0, however large a transition.
  EXPECT_EQ(TransitionsPerAssignment(4096, 4096, 1024, 8000), 1u);
  EXPECT_EQ(TransitionsPerAssignment(4, 1, 512 * 1024, 0), 1u);
}

TEST(AssignmentSizingTest, FullAssignmentsWhileMuchIsMissing) {
  // 5000 episodes missing over 2 workers: half of it in the first round would
  // be 1250 each, more than one message holds (2000 / 20 = 100 episodes).
  const CollectionProgress start{
      .budget = 100000, .prior_episode_length = 20, .live_workers = 2};
  AssignmentRounds rounds;
  EXPECT_EQ(rounds.Next(start, {.target_transitions = 2000}), 100u);
}

TEST(AssignmentSizingTest, TheIterationsOwnEpisodesOverrideThePrior) {
  const CollectionProgress p{.budget = 100000,
                             .received_transitions = 500,
                             .received_episodes = 10,
                             .prior_episode_length = 200,
                             .live_workers = 1};
  EXPECT_DOUBLE_EQ(EstimatedEpisodeLength(p), 50.0);
  AssignmentRounds rounds;
  EXPECT_EQ(rounds.Next(p, {.target_transitions = 2000}), 40u);
}

// Plays a collection in which nothing comes back until everything needed is
// handed out; returns the assignments' sizes in the order they were made.
std::vector<size_t> HandOut(size_t budget_episodes, size_t workers) {
  CollectionProgress p{.budget = budget_episodes,
                       .prior_episode_length = 1,
                       .live_workers = workers};
  AssignmentRounds rounds;
  std::vector<size_t> sizes;
  while (const size_t episodes = rounds.Next(p, {.target_transitions = 1000})) {
    sizes.push_back(episodes);
    p.pending_episodes += episodes;
  }
  return sizes;
}

TEST(AssignmentSizingTest, EveryWorkerOfARoundGetsTheSameShare) {
  // 800 episodes over 4 workers: rounds of 4 × 100, 4 × 50, 4 × 25, then
  // 4 × 13 (of 100 missing), then what is left.
  const std::vector<size_t> sizes = HandOut(800, 4);
  ASSERT_GE(sizes.size(), 16u);
  const std::vector<size_t> first(sizes.begin(), sizes.begin() + 16);
  EXPECT_EQ(first, (std::vector<size_t>{100, 100, 100, 100, 50, 50, 50, 50, 25,
                                        25, 25, 25, 13, 13, 13, 13}));
  size_t total = 0;
  for (const size_t size : sizes) total += size;
  EXPECT_EQ(total, 800u);  // the budget, not a whole assignment more
}

TEST(AssignmentSizingTest, WorkIsLeftForActorsThatComeLate) {
  // After one assignment per worker, half the iteration is still to hand out.
  const std::vector<size_t> sizes = HandOut(1000, 10);
  size_t first_round = 0;
  for (size_t i = 0; i < 10; ++i) first_round += sizes[i];
  EXPECT_EQ(first_round, 500u);
  EXPECT_GT(sizes.size(), 20u);
}

TEST(AssignmentSizingTest, ARoundSizedForLostWorkersStartsAgain) {
  CollectionProgress p{
      .budget = 800, .prior_episode_length = 1, .live_workers = 8};
  AssignmentRounds rounds;
  EXPECT_EQ(rounds.Next(p, {.target_transitions = 1000}), 50u);
  p.pending_episodes = 50;
  p.live_workers = 2;  // six of the round's seven left are gone
  EXPECT_EQ(rounds.Next(p, {.target_transitions = 1000}), 188u);  // 750 / 4
}

TEST(AssignmentSizingTest, NothingWhenPendingWorkIsExpectedToFillTheBudget) {
  const CollectionProgress p{.budget = 10000,
                             .received_transitions = 9000,
                             .received_episodes = 900,
                             .pending_episodes = 100,
                             .live_workers = 2};
  AssignmentRounds rounds;
  EXPECT_EQ(rounds.Next(p, {}), 0u);
  CollectionProgress short_by_one = p;
  short_by_one.pending_episodes = 99;
  EXPECT_EQ(rounds.Next(short_by_one, {}), 1u);
}

TEST(AssignmentSizingTest, BoundedAboveAndBelow) {
  const CollectionProgress long_episodes{.budget = 100000,
                                         .prior_episode_length = 5000};
  AssignmentRounds rounds;
  EXPECT_EQ(rounds.Next(long_episodes, {.target_transitions = 2000}), 1u);
  const CollectionProgress tiny{.budget = 1u << 30,
                                .prior_episode_length = 0};  // clamped to 1
  AssignmentRounds more_rounds;
  EXPECT_EQ(more_rounds.Next(
                tiny, {.target_transitions = 1u << 20, .max_episodes = 4096}),
            4096u);
}

}  // namespace
}  // namespace remps
