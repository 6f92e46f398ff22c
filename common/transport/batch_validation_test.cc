#include "common/transport/batch_validation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/cmdp/cartpole.h"

namespace remps {
namespace {

class BatchValidationTest : public ::testing::Test {
 protected:
  BatchMessage Good(uint64_t sequence = 0) const {
    BatchMessage m{.run_id = "run",
                   .actor_id = 2,
                   .policy_version = 5,
                   .configuration_version = 5,
                   .sequence_number = sequence,
                   .batch = TransitionBatch(4, 1, 2)};
    const std::vector<double> s{0.1, 0, 0.02, 0}, a{1};
    m.batch.Append(s, a, s, 9.5, DoneFlag::kRunning, 7, -0.69);
    m.batch.Append(s, a, s, 9.4, DoneFlag::kTerminal, 7, -0.69);
    return m;
  }
  // Validates, and records the sequence number of an accepted batch as the
  // learner does.
  BatchVerdict Check(const BatchMessage& m) {
    const BatchVerdict verdict = ValidateBatch(m, expected_, sequences_);
    if (verdict.accepted) sequences_[m.actor_id] = m.sequence_number;
    return verdict;
  }

  std::unique_ptr<CartPoleCmdp> env_ = *CartPoleCmdp::Create({});
  BatchExpectation expected_{.run_id = "run",
                             .policy_version = 5,
                             .configuration_version = 5,
                             .max_transitions = 100,
                             .spec = &env_->spec()};
  std::map<uint32_t, uint64_t> sequences_;
};

TEST_F(BatchValidationTest, AcceptsAGoodBatchAndRemembersItsSequenceNumber) {
  EXPECT_TRUE(Check(Good(0)).accepted);
  const BatchVerdict repeated = Check(Good(0));
  ASSERT_FALSE(repeated.accepted);
  EXPECT_EQ(repeated.rejection, BatchRejection::kRepeatedSequence);
  EXPECT_TRUE(Check(Good(1)).accepted);
}

TEST_F(BatchValidationTest, RejectsEachKindOfBadBatch) {
  BatchMessage m = Good();
  m.run_id = "other";
  EXPECT_EQ(Check(m).rejection, BatchRejection::kUnknownRun);
  m = Good();
  m.policy_version = 4;
  EXPECT_EQ(Check(m).rejection, BatchRejection::kStaleVersion);
  m = Good();
  m.configuration_version = 6;
  EXPECT_EQ(Check(m).rejection, BatchRejection::kFutureVersion);

  BatchMessage wrong_dims{.run_id = "run",
                          .policy_version = 5,
                          .configuration_version = 5,
                          .batch = TransitionBatch(3, 1, 1)};
  const std::vector<double> s3{0, 0, 0}, a{0};
  wrong_dims.batch.Append(s3, a, s3, 1, DoneFlag::kRunning, 0, -1);
  EXPECT_EQ(Check(wrong_dims).rejection, BatchRejection::kWrongDimensions);

  const std::vector<double> s{0, 0, 0, 0};
  BatchMessage nan{.run_id = "run",
                   .policy_version = 5,
                   .configuration_version = 5,
                   .batch = TransitionBatch(4, 1, 1)};
  nan.batch.Append(s, a, s, NAN, DoneFlag::kRunning, 0, -1);
  EXPECT_EQ(Check(nan).rejection, BatchRejection::kNonFinite);

  BatchMessage bad_action{.run_id = "run",
                          .policy_version = 5,
                          .configuration_version = 5,
                          .batch = TransitionBatch(4, 1, 1)};
  bad_action.batch.Append(s, std::vector<double>{2}, s, 1, DoneFlag::kRunning,
                          0, -1);
  const BatchVerdict verdict = Check(bad_action);
  EXPECT_EQ(verdict.rejection, BatchRejection::kActionOutOfRange);
  EXPECT_NE(verdict.reason.find("action 2"), std::string::npos);

  BatchMessage empty{.run_id = "run",
                     .policy_version = 5,
                     .configuration_version = 5,
                     .batch = TransitionBatch(4, 1, 0)};
  EXPECT_EQ(Check(empty).rejection, BatchRejection::kAbsurdSize);
  expected_.max_transitions = 1;
  EXPECT_EQ(Check(Good(9)).rejection, BatchRejection::kAbsurdSize);
  EXPECT_TRUE(sequences_.empty());  // nothing rejected was remembered
}

// The column checks run over whole columns at once; each fault, in any column
// and at any row, is still found and named by its row.
TEST_F(BatchValidationTest, FindsEachFaultInAnyColumnAtItsRow) {
  constexpr size_t kRows = 300;  // three whole episodes of 100
  expected_.max_transitions = kRows;
  auto batch = [&] {
    BatchMessage m{.run_id = "run",
                   .policy_version = 5,
                   .configuration_version = 5,
                   .sequence_number = 100,
                   .batch = TransitionBatch(4, 1, kRows)};
    const std::vector<double> s{0.1, 0, 0.02, 0};
    for (size_t i = 0; i < kRows; ++i)
      m.batch.Append(
          s, std::vector<double>{double(i % 2)}, s, 1,
          (i + 1) % 100 != 0 ? DoneFlag::kRunning : DoneFlag::kTerminal,
          i / 100, -0.69);
    return m;
  };
  struct Fault {
    const char* name;
    void (*apply)(TransitionBatch::OwnedColumns&, size_t row);
    BatchRejection kind;
  };
  const Fault faults[] = {
      {"NaN state", [](auto& c, size_t i) { c.states[4 * i + 3] = NAN; },
       BatchRejection::kNonFinite},
      {"infinite s'",
       [](auto& c, size_t i) { c.next_states[4 * i] = -INFINITY; },
       BatchRejection::kNonFinite},
      {"infinite reward", [](auto& c, size_t i) { c.rewards[i] = INFINITY; },
       BatchRejection::kNonFinite},
      {"NaN log-probability", [](auto& c, size_t i) { c.log_probs[i] = NAN; },
       BatchRejection::kNonFinite},
      {"NaN action", [](auto& c, size_t i) { c.actions[i] = NAN; },
       BatchRejection::kNonFinite},
      {"fractional action", [](auto& c, size_t i) { c.actions[i] = 0.5f; },
       BatchRejection::kActionOutOfRange},
      {"negative action", [](auto& c, size_t i) { c.actions[i] = -1; },
       BatchRejection::kActionOutOfRange},
      {"unknown done flag", [](auto& c, size_t i) { c.done[i] = 9; },
       BatchRejection::kWrongDimensions},
  };
  for (const Fault& fault : faults) {
    for (const size_t row : {size_t{0}, size_t{137}, kRows - 1}) {
      BatchMessage m = batch();
      TransitionBatch::OwnedColumns c = std::move(m.batch).ReleaseColumns();
      fault.apply(c, row);
      m.batch = *TransitionBatch::FromColumns(4, 1, std::move(c));
      const BatchVerdict verdict = Check(m);
      EXPECT_FALSE(verdict.accepted) << fault.name << " at " << row;
      EXPECT_EQ(verdict.rejection, fault.kind) << fault.name << " at " << row;
      EXPECT_NE(verdict.reason.find("transition " + std::to_string(row)),
                std::string::npos)
          << fault.name << ": " << verdict.reason;
    }
  }
  EXPECT_TRUE(Check(batch()).accepted);
}

TEST_F(BatchValidationTest, RejectsEpisodesThatAreNotWhole) {
  const std::vector<double> s{0, 0, 0, 0}, a{1};
  BatchMessage unfinished{.run_id = "run",
                          .policy_version = 5,
                          .configuration_version = 5,
                          .batch = TransitionBatch(4, 1, 2)};
  unfinished.batch.Append(s, a, s, 1, DoneFlag::kRunning, 3, -1);
  unfinished.batch.Append(s, a, s, 1, DoneFlag::kRunning, 3, -1);
  EXPECT_EQ(Check(unfinished).rejection, BatchRejection::kMalformedEpisode);
  BatchMessage ends_twice{.run_id = "run",
                          .policy_version = 5,
                          .configuration_version = 5,
                          .batch = TransitionBatch(4, 1, 2)};
  ends_twice.batch.Append(s, a, s, 1, DoneFlag::kTerminal, 3, -1);
  ends_twice.batch.Append(s, a, s, 1, DoneFlag::kTerminal, 3, -1);
  EXPECT_EQ(Check(ends_twice).rejection, BatchRejection::kMalformedEpisode);
}

}  // namespace
}  // namespace remps
