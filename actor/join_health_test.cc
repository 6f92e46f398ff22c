#include "actor/join_health.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

using namespace std::chrono_literals;
using Writer = JoinHealth::Writer;

const ParticipantId kLearner{1, 2, 3};

class JoinHealthTest : public ::testing::Test {
 protected:
  // Every stream of a healthy join, as the role reports them.
  void HearEverything() {
    health_.HeardParameters(kLearner);
    health_.HeardAssignment(kLearner, /*work=*/true);
    health_.HeardConfiguration();
    health_.SawWriter(Writer::kReports, true, true, true);
    health_.SawWriter(Writer::kBatches, true, true, true);
  }
  ManualClock clock_;
  JoinHealth health_{{.window = 5s, .keepalive_period = 5s}, clock_};
};

TEST_F(JoinHealthTest, NothingIsCheckedBeforeTheLearnerIsHeard) {
  clock_.Advance(10min);
  health_.SawWriter(Writer::kReports, false, false, true);
  EXPECT_FALSE(health_.Stalled());
  EXPECT_FALSE(health_.learner());
  EXPECT_FALSE(health_.Watching(Writer::kReports));
}

TEST_F(JoinHealthTest, AJoinWhoseStreamsAllWorkNeverStalls) {
  HearEverything();
  clock_.Advance(10min);
  EXPECT_FALSE(health_.Stalled());
  EXPECT_FALSE(health_.Watching(Writer::kReports));
  EXPECT_FALSE(health_.Watching(Writer::kBatches));
  EXPECT_EQ(health_.learner(), kLearner);
}

TEST_F(JoinHealthTest, AssignmentsWithoutParametersStallAfterTheWindow) {
  health_.HeardAssignment(kLearner, /*work=*/true);
  health_.SawWriter(Writer::kReports, true, true, true);
  health_.SawWriter(Writer::kBatches, true, true, false);
  clock_.Advance(5s);
  EXPECT_FALSE(health_.Stalled());
  clock_.Advance(1ms);
  ASSERT_TRUE(health_.Stalled());
  EXPECT_EQ(*health_.Stalled(),
            "no parameters arrived 5 s after the learner's first assignment");
}

TEST_F(JoinHealthTest, KeepalivesWithoutParametersAreALearnerThatWaits) {
  // A learner waiting for its configurator (or for `remps approve`) has
  // published no parameters yet; only work proves that it has.
  health_.HeardAssignment(kLearner, /*work=*/false);
  health_.SawWriter(Writer::kReports, true, true, true);
  health_.SawWriter(Writer::kBatches, true, true, false);
  clock_.Advance(1h);
  EXPECT_FALSE(health_.Stalled());
}

TEST_F(JoinHealthTest, UndecodableMessagesWithoutPauseAreAStall) {
  // Nothing of the learner is heard: only the bus's count says why.
  for (uint64_t total = 1; total <= 6; ++total) {  // for 5 s: the window
    health_.SawUndecodable(total);
    EXPECT_FALSE(health_.Stalled()) << total;
    clock_.Advance(1s);
  }
  health_.SawUndecodable(7);  // 6 s after the first
  ASSERT_TRUE(health_.Stalled());
  EXPECT_EQ(*health_.Stalled(),
            "messages this participant has no key to decode have kept "
            "arriving for 6 s");
  clock_.Advance(3001ms);  // they stopped: the keys came after all
  EXPECT_FALSE(health_.Stalled());
}

TEST_F(JoinHealthTest, ReportsAMatchedReaderNeverAcknowledgesAreAStall) {
  // Nothing of the learner arrives: it waits for this actor, whose reports
  // it cannot decode.
  health_.SawReportsUnheard(/*matched=*/false, /*acknowledged=*/true);
  clock_.Advance(1min);  // no reader yet: nobody to acknowledge
  EXPECT_FALSE(health_.Stalled());
  health_.SawReportsUnheard(true, false);
  clock_.Advance(3s);
  health_.SawReportsUnheard(true, true);  // acknowledged after all
  clock_.Advance(3s);
  health_.SawReportsUnheard(true, false);
  clock_.Advance(5s);
  health_.SawReportsUnheard(true, false);
  EXPECT_FALSE(health_.Stalled());
  clock_.Advance(1ms);
  ASSERT_TRUE(health_.Stalled());
  EXPECT_EQ(*health_.Stalled(),
            "a matched reader has acknowledged none of this actor's reports "
            "for 5 s, and nothing of the learner arrived");
  health_.HeardAssignment(kLearner, /*work=*/false);  // the learner is heard
  EXPECT_FALSE(health_.Stalled());
}

TEST_F(JoinHealthTest, HandshakesThatPauseBetweenThemAreNoStall) {
  // Bursts of a few messages while other participants' handshakes run.
  uint64_t total = 0;
  for (int burst = 0; burst < 6; ++burst) {
    for (int k = 0; k < 3; ++k) {
      health_.SawUndecodable(++total);
      clock_.Advance(500ms);
    }
    EXPECT_FALSE(health_.Stalled()) << burst;
    clock_.Advance(3500ms);
  }
  EXPECT_FALSE(health_.Stalled());
}

TEST_F(JoinHealthTest, UndecodableMessagesAfterEveryStreamWorkedAreNoStall) {
  HearEverything();
  for (uint64_t total = 1; total <= 20; ++total) {
    health_.SawUndecodable(total);
    clock_.Advance(1s);
  }
  EXPECT_FALSE(health_.Stalled());
}

TEST_F(JoinHealthTest, ParametersWithoutAssignmentsWaitForAKeepalivePeriod) {
  health_.HeardParameters(kLearner);
  health_.SawWriter(Writer::kReports, true, true, true);
  health_.SawWriter(Writer::kBatches, true, true, false);
  clock_.Advance(10s);
  EXPECT_FALSE(health_.Stalled());
  clock_.Advance(1ms);
  ASSERT_TRUE(health_.Stalled());
  EXPECT_NE(health_.Stalled()->find("no assignment or keepalive arrived 10 s"),
            std::string::npos);
  health_.HeardAssignment(kLearner, /*work=*/true);
  EXPECT_FALSE(health_.Stalled());
}

TEST_F(JoinHealthTest, AnAssignmentThatWaitsForAConfigurationStalls) {
  health_.HeardParameters(kLearner);
  health_.HeardAssignment(kLearner, /*work=*/true);
  health_.SawWriter(Writer::kReports, true, true, true);
  health_.SawWriter(Writer::kBatches, true, true, false);
  clock_.Advance(1min);
  health_.WaitingForConfiguration(true);
  clock_.Advance(5s);
  EXPECT_FALSE(health_.Stalled());
  health_.WaitingForConfiguration(true);  // still waiting: the clock runs on
  clock_.Advance(1ms);
  ASSERT_TRUE(health_.Stalled());
  EXPECT_NE(health_.Stalled()->find("configuration"), std::string::npos);
  health_.HeardConfiguration();
  EXPECT_FALSE(health_.Stalled());
}

TEST_F(JoinHealthTest, AWriterTheLearnerNeverMatchesStalls) {
  health_.HeardParameters(kLearner);
  health_.HeardAssignment(kLearner, /*work=*/true);
  health_.SawWriter(Writer::kBatches, true, true, false);
  health_.SawWriter(Writer::kReports, false, true, true);
  clock_.Advance(5001ms);
  ASSERT_TRUE(health_.Stalled());
  EXPECT_EQ(*health_.Stalled(),
            "the learner has not matched this actor's reports 5 s after it "
            "was heard");
}

TEST_F(JoinHealthTest, UnacknowledgedReportsStallOnceTheyOutlastTheWindow) {
  health_.HeardParameters(kLearner);
  health_.HeardAssignment(kLearner, /*work=*/true);
  health_.SawWriter(Writer::kBatches, true, true, false);
  health_.SawWriter(Writer::kReports, true, false, true);
  clock_.Advance(5s);
  health_.SawWriter(Writer::kReports, true, false, true);
  EXPECT_FALSE(health_.Stalled());
  clock_.Advance(1ms);
  ASSERT_TRUE(health_.Stalled());
  EXPECT_NE(health_.Stalled()->find("acknowledged none of this actor's "
                                    "reports"),
            std::string::npos);
}

TEST_F(JoinHealthTest, BatchesGetTwiceTheWindowToBeAcknowledged) {
  health_.HeardParameters(kLearner);
  health_.HeardAssignment(kLearner, /*work=*/true);
  health_.SawWriter(Writer::kReports, true, true, true);
  // Matched and nothing written: acknowledged proves nothing yet.
  health_.SawWriter(Writer::kBatches, true, true, false);
  EXPECT_TRUE(health_.Watching(Writer::kBatches));
  health_.SawWriter(Writer::kBatches, true, false, true);
  clock_.Advance(10s);
  EXPECT_FALSE(health_.Stalled());
  clock_.Advance(1ms);
  ASSERT_TRUE(health_.Stalled());
  EXPECT_NE(health_.Stalled()->find("batches for 10 s"), std::string::npos);
}

TEST_F(JoinHealthTest, AStreamThatWorkedOnceIsNotCheckedAgain) {
  HearEverything();
  // A learner that later stops acknowledging (busy, or gone) is the silence
  // rules' business, not a stalled join.
  health_.SawWriter(Writer::kReports, true, false, true);
  health_.SawWriter(Writer::kBatches, false, false, true);
  clock_.Advance(1h);
  EXPECT_FALSE(health_.Stalled());
}

}  // namespace
}  // namespace remps
