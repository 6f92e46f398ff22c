#include "common/transport/dds/conversions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

BatchMessage Sample() {
  BatchMessage m{.run_id = "r1",
                 .actor_id = 3,
                 .policy_version = 9,
                 .configuration_version = 8,
                 .sequence_number = 41,
                 .batch = TransitionBatch(2, 1, 3)};
  const std::vector<double> s0{1, 0}, s1{0, 1};
  m.batch.Append(s0, std::vector<double>{0}, s1, 0, DoneFlag::kRunning, 11,
                 -0.2);
  m.batch.Append(s1, std::vector<double>{1}, s1, 8, DoneFlag::kRunning, 11,
                 -1.6);
  m.batch.Append(s1, std::vector<double>{0}, s0, 2, DoneFlag::kBudgetCut, 11,
                 -0.2);
  return m;
}

TEST(ConversionsTest, BatchRoundTripsExactly) {
  const BatchMessage original = Sample();
  wire::TransitionBatch on_wire;
  ToWire(original, on_wire);
  EXPECT_EQ(on_wire.s().size(), 6u);
  const auto back = FromWire(on_wire);
  ASSERT_TRUE(back.has_value()) << back.error().message();
  EXPECT_EQ(back->run_id, "r1");
  EXPECT_EQ(back->sequence_number, 41u);
  ASSERT_EQ(back->batch.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back->batch.state(i)[1], original.batch.state(i)[1]);
    EXPECT_EQ(back->batch.next_state(i)[0], original.batch.next_state(i)[0]);
    EXPECT_EQ(back->batch.action(i)[0], original.batch.action(i)[0]);
    EXPECT_EQ(back->batch.reward(i), original.batch.reward(i));
    EXPECT_EQ(back->batch.done(i), original.batch.done(i));
    EXPECT_EQ(back->batch.behaviour_log_prob(i),
              original.batch.behaviour_log_prob(i));
  }
}

TEST(ConversionsTest, LentStorageCarriesTheNextBatchWithoutNewMemory) {
  // The storage of a batch that is no longer needed goes back into the wire
  // sample; the next batch taken over from it lives in that same memory.
  BatchMessage spent = Sample();
  const float* states = spent.batch.columns().states.data();
  const uint64_t* ids = spent.batch.columns().episode_ids.data();
  TransitionBatch::OwnedColumns spare = std::move(spent.batch).ReleaseColumns();
  wire::TransitionBatch on_wire;
  LendStorage(spare, on_wire);
  EXPECT_EQ(on_wire.s().data(), states);

  ToWire(Sample(), on_wire);  // as a take would: same sizes, in place
  EXPECT_EQ(on_wire.s().data(), states);
  const auto back = FromWire(std::move(on_wire), std::move(spare.episode_ids));
  ASSERT_TRUE(back.has_value()) << back.error().message();
  EXPECT_EQ(back->batch.columns().states.data(), states);
  EXPECT_EQ(back->batch.columns().episode_ids.data(), ids);
  EXPECT_EQ(back->batch.episode_id(2), 11u);
  EXPECT_EQ(back->batch.reward(1), 8.0f);
}

TEST(ConversionsTest, InconsistentOrAbsurdBatchesAreRejectedUnread) {
  wire::TransitionBatch on_wire;
  ToWire(Sample(), on_wire);
  wire::TransitionBatch short_states = on_wire;
  short_states.s().pop_back();
  EXPECT_THAT(FromWire(short_states), HasError(ErrorCode::kInvalidArgument));
  wire::TransitionBatch huge = on_wire;
  huge.num_transitions(kMaxWireTransitions + 1);
  const auto rejected = FromWire(huge);
  ASSERT_FALSE(rejected.has_value());
  EXPECT_NE(rejected.error().message().find("absurd"), std::string::npos);
  wire::TransitionBatch zero_dim = on_wire;
  zero_dim.state_dim(0);
  EXPECT_THAT(FromWire(zero_dim), HasError(ErrorCode::kOutOfRange));
}

TEST(ConversionsTest, ParametersRoundTripAndNonFiniteIsRejected) {
  wire::ParameterUpdate on_wire;
  ToWire(ParameterMessage{.run_id = "r", .version = 4, .theta = {0.5, -1}},
         on_wire);
  const auto back = FromWire(on_wire);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->theta, (std::vector<double>{0.5, -1}));
  on_wire.theta(std::vector<double>{0.5, NAN});
  EXPECT_THAT(FromWire(on_wire), HasError(ErrorCode::kInvalidArgument));
}

TEST(ConversionsTest, AssignmentsAndDismissalsRoundTrip) {
  wire::WorkAssignment on_wire;
  ToWire(AssignmentMessage{.run_id = "r",
                           .actor_id = 2,
                           .iteration = 5,
                           .sequence_number = 17,
                           .episode_ids = {8, 9}},
         on_wire);
  auto back = FromWire(on_wire);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->episode_ids, (std::vector<uint64_t>{8, 9}));
  EXPECT_FALSE(back->dismissed.has_value());

  const ParticipantId dismissed = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  ToWire(
      AssignmentMessage{.run_id = "r", .actor_id = 2, .dismissed = dismissed},
      on_wire);
  back = FromWire(on_wire);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->dismissed, dismissed);
  EXPECT_EQ(back->actor_id, 2u);
  EXPECT_TRUE(back->episode_ids.empty());
  // Work without episodes, or a dismissal with some, is malformed.
  on_wire.episode_ids({3});
  EXPECT_THAT(FromWire(on_wire), HasError(ErrorCode::kInvalidArgument));
  on_wire.dismissal(false);
  on_wire.episode_ids({});
  EXPECT_THAT(FromWire(on_wire), HasError(ErrorCode::kInvalidArgument));
}

// What the learner sends while it waits (a manual approval): addressed to no
// actor, no episodes. Actors must read it to know their learner lives.
TEST(ConversionsTest, AKeepaliveRoundTrips) {
  wire::WorkAssignment on_wire;
  ToWire(
      AssignmentMessage{
          .run_id = "r", .actor_id = kUnassignedActorId, .sequence_number = 41},
      on_wire);
  const auto back = FromWire(on_wire);
  ASSERT_TRUE(back.has_value()) << back.error().message();
  EXPECT_EQ(back->actor_id, kUnassignedActorId);
  EXPECT_EQ(back->sequence_number, 41u);
  EXPECT_TRUE(back->episode_ids.empty());
  EXPECT_FALSE(back->granted || back->dismissed);
}

TEST(ConversionsTest, IdGrantsRoundTripAndMustNameAnId) {
  const ParticipantId newcomer = {9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 9, 1};
  wire::WorkAssignment on_wire;
  ToWire(AssignmentMessage{.run_id = "r", .actor_id = 4, .granted = newcomer},
         on_wire);
  auto back = FromWire(on_wire);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->granted, newcomer);
  EXPECT_FALSE(back->dismissed.has_value());
  EXPECT_EQ(back->actor_id, 4u);
  on_wire.actor_id(kUnassignedActorId);
  EXPECT_THAT(FromWire(on_wire), HasError(ErrorCode::kInvalidArgument));
  on_wire.actor_id(4);
  on_wire.dismissal(true);  // both at once
  EXPECT_THAT(FromWire(on_wire), HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps
