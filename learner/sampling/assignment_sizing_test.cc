#include "learner/sampling/assignment_sizing.h"

#include <gtest/gtest.h>

#include <cmath>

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
  const CollectionProgress start{
      .budget = 100000, .prior_episode_length = 20, .live_workers = 2};
  EXPECT_EQ(NextAssignmentEpisodes(start, {.target_transitions = 2000}), 100u);
}

TEST(AssignmentSizingTest, TheIterationsOwnEpisodesOverrideThePrior) {
  const CollectionProgress p{.budget = 100000,
                             .received_transitions = 500,
                             .received_episodes = 10,
                             .prior_episode_length = 200,
                             .live_workers = 1};
  EXPECT_DOUBLE_EQ(EstimatedEpisodeLength(p), 50.0);
  EXPECT_EQ(NextAssignmentEpisodes(p, {.target_transitions = 2000}), 40u);
}

TEST(AssignmentSizingTest, TheLastEpisodesAreSpreadOverTheActors) {
  // 1000 transitions missing, 10 per episode: 100 episodes over 4 actors.
  const CollectionProgress p{.budget = 10000,
                             .received_transitions = 9000,
                             .received_episodes = 900,
                             .live_workers = 4};
  EXPECT_EQ(NextAssignmentEpisodes(p, {.target_transitions = 2000}), 25u);
}

TEST(AssignmentSizingTest, NothingWhenPendingWorkIsExpectedToFillTheBudget) {
  const CollectionProgress p{.budget = 10000,
                             .received_transitions = 9000,
                             .received_episodes = 900,
                             .pending_episodes = 100,
                             .live_workers = 2};
  EXPECT_EQ(NextAssignmentEpisodes(p, {}), 0u);
  CollectionProgress short_by_one = p;
  short_by_one.pending_episodes = 99;
  EXPECT_EQ(NextAssignmentEpisodes(short_by_one, {}), 1u);
}

TEST(AssignmentSizingTest, BoundedAboveAndBelow) {
  const CollectionProgress long_episodes{.budget = 100000,
                                         .prior_episode_length = 5000};
  EXPECT_EQ(NextAssignmentEpisodes(long_episodes, {.target_transitions = 2000}),
            1u);
  const CollectionProgress tiny{.budget = 1u << 30,
                                .prior_episode_length = 0};  // clamped to 1
  EXPECT_EQ(NextAssignmentEpisodes(
                tiny, {.target_transitions = 1u << 20, .max_episodes = 4096}),
            4096u);
}

}  // namespace
}  // namespace remps
