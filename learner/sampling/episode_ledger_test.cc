#include "learner/sampling/episode_ledger.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

TEST(EpisodeLedgerTest, ThePrefixGrowsOnlyOverConsecutiveEpisodes) {
  EpisodeLedger ledger;
  ledger.Assign(0, 1, {0, 1});
  ledger.Assign(1, 2, {2, 3});
  EXPECT_EQ(ledger.pending_episodes(), 4u);
  EXPECT_TRUE(ledger.Receive(2, {.message = 0, .begin = 0, .length = 5}));
  EXPECT_EQ(ledger.prefix_transitions(), 0u);  // episode 0 is missing
  EXPECT_TRUE(ledger.Receive(0, {.message = 1, .begin = 0, .length = 7}));
  EXPECT_EQ(ledger.prefix_transitions(), 7u);
  EXPECT_TRUE(ledger.Receive(1, {.message = 1, .begin = 7, .length = 3}));
  EXPECT_EQ(ledger.prefix_transitions(), 15u);  // 0, 1 and 2
  EXPECT_EQ(ledger.received_transitions(), 15u);
  EXPECT_EQ(ledger.received_episodes(), 3u);
  EXPECT_EQ(ledger.pending_episodes(), 1u);
  EXPECT_EQ(ledger.slice(1).begin, 7u);
}

TEST(EpisodeLedgerTest, FinishedAssignmentsLeaveTheFlight) {
  EpisodeLedger ledger;
  ledger.Assign(0, 1, {0});
  ledger.Assign(1, 1, {1});
  EXPECT_EQ(ledger.InFlight(1), 2);
  ledger.Receive(0, {.length = 1});
  EXPECT_EQ(ledger.InFlight(1), 1);
  EXPECT_EQ(ledger.ActorsWithWork(), (std::vector<uint32_t>{1}));
  ledger.Receive(1, {.length = 1});
  EXPECT_EQ(ledger.InFlight(1), 0);
  EXPECT_TRUE(ledger.ActorsWithWork().empty());
}

TEST(EpisodeLedgerTest, DuplicatesAndStrangersAreNotCounted) {
  EpisodeLedger ledger;
  ledger.Assign(0, 1, {0, 1});
  EXPECT_TRUE(ledger.IsAssignedTo(0, 1));
  EXPECT_FALSE(ledger.IsAssignedTo(0, 2));
  EXPECT_FALSE(ledger.IsAssignedTo(9, 1));  // never assigned
  EXPECT_TRUE(ledger.Receive(0, {.length = 4}));
  EXPECT_FALSE(ledger.Receive(0, {.length = 4}));
  EXPECT_FALSE(ledger.Receive(9, {.length = 4}));
  EXPECT_EQ(ledger.received_transitions(), 4u);
  EXPECT_EQ(ledger.pending_episodes(), 1u);
}

TEST(EpisodeLedgerTest, WithdrawnEpisodesGoToTheNextOwner) {
  EpisodeLedger ledger;
  ledger.Assign(0, 1, {0, 1, 2});
  ledger.Assign(1, 2, {3});
  ledger.Receive(1, {.length = 2});
  const std::vector<uint64_t> missing = ledger.Withdraw(1);
  EXPECT_EQ(missing, (std::vector<uint64_t>{0, 2}));
  EXPECT_EQ(ledger.pending_episodes(), 1u);  // episode 3, actor 2's
  EXPECT_EQ(ledger.InFlight(1), 0);
  EXPECT_TRUE(ledger.IsAssignedTo(0, 1));  // until assigned again
  ledger.Assign(2, 2, missing);
  EXPECT_FALSE(ledger.IsAssignedTo(0, 1));
  EXPECT_TRUE(ledger.IsAssignedTo(0, 2));
  EXPECT_EQ(ledger.pending_episodes(), 3u);
  ledger.Receive(0, {.length = 1});
  ledger.Receive(2, {.length = 1});
  EXPECT_EQ(ledger.InFlight(2), 1);  // assignment 1 (episode 3) remains
}

TEST(EpisodeLedgerTest, OneAssignmentCanBeWithdrawnAlone) {
  EpisodeLedger ledger;
  ledger.Assign(0, 1, {0, 1});
  ledger.Assign(1, 1, {2});
  ledger.Receive(1, {.length = 3});
  EXPECT_EQ(ledger.Outstanding(),
            (std::vector<std::pair<uint64_t, uint32_t>>{{0, 1}, {1, 1}}));
  EXPECT_EQ(ledger.WithdrawAssignment(0), (std::vector<uint64_t>{0}));
  EXPECT_EQ(ledger.InFlight(1), 1);
  EXPECT_EQ(ledger.pending_episodes(), 1u);           // episode 2
  EXPECT_TRUE(ledger.WithdrawAssignment(0).empty());  // already gone
  EXPECT_TRUE(ledger.WithdrawAssignment(7).empty());  // never existed
}

}  // namespace
}  // namespace remps
