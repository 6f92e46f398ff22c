#include "common/transport/dds/transition_blocks.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

namespace remps {
namespace {

constexpr BlockAssembler::WriterId kWriterA{1};
constexpr BlockAssembler::WriterId kWriterB{2};

// `episodes` episodes of `length` transitions each, of state dim 3: within an
// episode s' is the next s; the last transition of each ends the episode.
// With `jump_at` ≥ 0, transition `jump_at` of the first episode has an s'
// that is not the next s (an environment that teleports).
BatchMessage Episodes(size_t episodes, size_t length, int jump_at = -1,
                      uint64_t sequence = 5) {
  BatchMessage m{.run_id = "run-7",
                 .actor_id = 3,
                 .policy_version = 11,
                 .configuration_version = 10,
                 .sequence_number = sequence,
                 .batch = TransitionBatch(3, 2, episodes * length)};
  for (size_t e = 0; e < episodes; ++e) {
    for (size_t t = 0; t < length; ++t) {
      auto state = [&](size_t k) {
        return std::vector<double>{e + 0.5, k * 0.25, -1.0 * k};
      };
      std::vector<double> next = state(t + 1);
      if (static_cast<int>(t) == jump_at && e == 0) next[0] = 99;
      const DoneFlag done =
          t + 1 < length ? DoneFlag::kRunning : DoneFlag::kTerminal;
      m.batch.Append(state(t), std::vector<double>{t * 0.5, -0.5}, next,
                     0.1 * t, done, 100 + e, -0.7 - 0.01 * t);
    }
  }
  return m;
}

void ExpectSameBatch(const BatchMessage& a, const BatchMessage& b) {
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.actor_id, b.actor_id);
  EXPECT_EQ(a.policy_version, b.policy_version);
  EXPECT_EQ(a.configuration_version, b.configuration_version);
  EXPECT_EQ(a.sequence_number, b.sequence_number);
  ASSERT_EQ(a.batch.state_dim(), b.batch.state_dim());
  ASSERT_EQ(a.batch.action_dim(), b.batch.action_dim());
  ASSERT_EQ(a.batch.size(), b.batch.size());
  const TransitionColumns x = a.batch.columns(), y = b.batch.columns();
  auto same = [](auto p, auto q) {
    return p.size() == q.size() &&
           std::memcmp(p.data(), q.data(), p.size_bytes()) == 0;
  };
  EXPECT_TRUE(same(x.states, y.states));
  EXPECT_TRUE(same(x.actions, y.actions));
  EXPECT_TRUE(same(x.next_states, y.next_states));
  EXPECT_TRUE(same(x.rewards, y.rewards));
  EXPECT_TRUE(same(x.log_probs, y.log_probs));
  EXPECT_TRUE(same(x.done, y.done));
  EXPECT_TRUE(same(x.episode_ids, y.episode_ids));
}

// Sends `m` block by block through `assembler` as `writer`; returns what the
// last block completed.
std::optional<Result<BatchMessage>> Send(
    const BatchMessage& m, BlockAssembler& assembler,
    const BlockAssembler::WriterId& writer) {
  auto ranges = PlanBlocks(m);
  if (!ranges) return Result<BatchMessage>(std::unexpected(ranges.error()));
  auto block = std::make_unique<wire::TransitionBlock>();
  std::optional<Result<BatchMessage>> done;
  for (size_t k = 0; k < ranges->size(); ++k) {
    EncodeBlock(m, (*ranges)[k], k, ranges->size(), *block);
    done = assembler.Add(*block, writer);
    if (k + 1 < ranges->size()) {
      EXPECT_FALSE(done.has_value()) << k;
    }
  }
  return done;
}

TEST(TransitionBlocksTest, ABatchRoundTripsBitForBitWithEachSNextSentOnce) {
  const BatchMessage original = Episodes(4, 25);
  auto ranges = PlanBlocks(original);
  ASSERT_TRUE(ranges.has_value());
  ASSERT_EQ(ranges->size(), 1u);
  auto block = std::make_unique<wire::TransitionBlock>();
  EncodeBlock(original, (*ranges)[0], 0, 1, *block);
  // 100 rows of s (3), a (2), reward and log-probability, and the s' of the
  // 4 episodes' last rows only.
  EXPECT_EQ(block->num_values(), 100u * 7 + 4 * 3);
  BlockAssembler assembler;
  auto back = assembler.Add(*block, kWriterA);
  ASSERT_TRUE(back.has_value());
  ASSERT_TRUE(back->has_value()) << back->error().message();
  ExpectSameBatch(**back, original);
  EXPECT_EQ(assembler.pending(), 0u);
}

TEST(TransitionBlocksTest, AnSNextThatIsNotTheNextSIsSentAndKept) {
  const BatchMessage original = Episodes(2, 10, /*jump_at=*/3);
  BlockAssembler assembler;
  auto block = std::make_unique<wire::TransitionBlock>();
  EncodeBlock(original, {0, 20}, 0, 1, *block);
  EXPECT_EQ(block->num_values(), 20u * 7 + 3 * 3);
  auto back = assembler.Add(*block, kWriterA);
  ASSERT_TRUE(back.has_value() && back->has_value());
  ExpectSameBatch(**back, original);
  EXPECT_EQ((*back)->batch.next_state(3)[0], 99.0f);
}

TEST(TransitionBlocksTest, ALargeBatchTravelsInPartsInterleavedWithOthers) {
  // 30 000 rows exceed a block's 8192: four parts, the last partial.
  const BatchMessage a = Episodes(300, 100, -1, 1),
                     b = Episodes(200, 150, -1, 2);
  auto ranges_a = PlanBlocks(a), ranges_b = PlanBlocks(b);
  ASSERT_TRUE(ranges_a.has_value() && ranges_b.has_value());
  ASSERT_EQ(ranges_a->size(), 4u);
  ASSERT_EQ(ranges_b->size(), 4u);
  BlockAssembler assembler;
  auto block = std::make_unique<wire::TransitionBlock>();
  std::optional<Result<BatchMessage>> done_a, done_b;
  for (size_t k = 0; k < 4; ++k) {
    EncodeBlock(a, (*ranges_a)[k], k, 4, *block);
    done_a = assembler.Add(*block, kWriterA);
    EncodeBlock(b, (*ranges_b)[k], k, 4, *block);
    done_b = assembler.Add(*block, kWriterB);
    if (k < 3) {
      EXPECT_FALSE(done_a.has_value() || done_b.has_value());
      EXPECT_EQ(assembler.pending(), 2u);
    }
  }
  ASSERT_TRUE(done_a.has_value() && done_a->has_value());
  ASSERT_TRUE(done_b.has_value() && done_b->has_value());
  ExpectSameBatch(**done_a, a);
  ExpectSameBatch(**done_b, b);
}

TEST(TransitionBlocksTest, ABatchSentAgainAfterAFailedWriteStartsAfresh) {
  const BatchMessage m = Episodes(300, 100);
  auto ranges = PlanBlocks(m);
  ASSERT_TRUE(ranges.has_value());
  BlockAssembler assembler;
  auto block = std::make_unique<wire::TransitionBlock>();
  EncodeBlock(m, (*ranges)[0], 0, ranges->size(), *block);
  EXPECT_FALSE(assembler.Add(*block, kWriterA).has_value());
  auto done = Send(m, assembler, kWriterA);
  ASSERT_TRUE(done.has_value() && done->has_value());
  ExpectSameBatch(**done, m);
}

TEST(TransitionBlocksTest, RecycledStorageCarriesTheNextBatch) {
  BlockAssembler assembler;
  auto first = Send(Episodes(4, 25), assembler, kWriterA);
  ASSERT_TRUE(first.has_value() && first->has_value());
  const float* states = (*first)->batch.columns().states.data();
  assembler.Recycle(std::move((*first)->batch).ReleaseColumns());
  const BatchMessage next = Episodes(3, 20, -1, 6);
  auto second = Send(next, assembler, kWriterA);
  ASSERT_TRUE(second.has_value() && second->has_value());
  EXPECT_EQ((*second)->batch.columns().states.data(), states);
  ExpectSameBatch(**second, next);
}

// A valid one-block encoding of a small batch, to be damaged.
std::unique_ptr<wire::TransitionBlock> GoodBlock() {
  auto block = std::make_unique<wire::TransitionBlock>();
  EncodeBlock(Episodes(2, 5), {0, 10}, 0, 1, *block);
  return block;
}

TEST(TransitionBlocksTest, MalformedBlocksAreRejectedNamingTheFault) {
  struct Case {
    const char* name;
    void (*damage)(wire::TransitionBlock&);
    ErrorCode code;
    const char* says;
  };
  const Case cases[] = {
      {"no rows", [](wire::TransitionBlock& b) { b.num_transitions(0); },
       ErrorCode::kOutOfRange, "absurd"},
      {"more rows than a block",
       [](wire::TransitionBlock& b) { b.num_transitions(kBlockRows + 1); },
       ErrorCode::kOutOfRange, "absurd"},
      {"no state", [](wire::TransitionBlock& b) { b.state_dim(0); },
       ErrorCode::kOutOfRange, "absurd"},
      {"no parts", [](wire::TransitionBlock& b) { b.parts(0); },
       ErrorCode::kOutOfRange, "absurd"},
      {"part beyond parts", [](wire::TransitionBlock& b) { b.part(1); },
       ErrorCode::kOutOfRange, "absurd"},
      {"long run id", [](wire::TransitionBlock& b) { b.run_id_length(65); },
       ErrorCode::kOutOfRange, "absurd"},
      {"values beyond the block",
       [](wire::TransitionBlock& b) { b.num_values(kBlockValues + 1); },
       ErrorCode::kOutOfRange, "absurd"},
      {"values that the rows do not need",
       [](wire::TransitionBlock& b) { b.num_values(b.num_values() + 1); },
       ErrorCode::kInvalidArgument, "values where its rows need"},
      {"an unmarked row dropped from the count",
       [](wire::TransitionBlock& b) { b.done()[2] |= kExplicitNextState; },
       ErrorCode::kInvalidArgument, "values where its rows need"},
      {"a last row without s'",
       [](wire::TransitionBlock& b) { b.done()[9] = 1; },
       ErrorCode::kInvalidArgument, "no next state"},
      {"a state dim that the values do not match",
       [](wire::TransitionBlock& b) { b.state_dim(4); },
       ErrorCode::kInvalidArgument, "values where its rows need"},
  };
  for (const Case& c : cases) {
    auto block = GoodBlock();
    c.damage(*block);
    BlockAssembler assembler;
    auto result = assembler.Add(*block, kWriterA);
    ASSERT_TRUE(result.has_value()) << c.name;
    ASSERT_FALSE(result->has_value()) << c.name;
    EXPECT_EQ(result->error().code(), c.code) << c.name;
    EXPECT_NE(result->error().message().find(c.says), std::string::npos)
        << c.name << ": " << result->error().message();
  }
}

TEST(TransitionBlocksTest, APartThatDoesNotContinueItsBatchDropsIt) {
  const BatchMessage m = Episodes(300, 100);
  auto ranges = PlanBlocks(m);
  ASSERT_TRUE(ranges.has_value());
  auto block = std::make_unique<wire::TransitionBlock>();
  BlockAssembler assembler;
  // Part 1 without part 0.
  EncodeBlock(m, (*ranges)[1], 1, ranges->size(), *block);
  auto orphan = assembler.Add(*block, kWriterA);
  ASSERT_TRUE(orphan.has_value() && !orphan->has_value());
  EXPECT_NE(orphan->error().message().find("does not continue"),
            std::string::npos);
  // Part 1 of another batch after part 0 of this one.
  EncodeBlock(m, (*ranges)[0], 0, ranges->size(), *block);
  EXPECT_FALSE(assembler.Add(*block, kWriterA).has_value());
  EncodeBlock(m, (*ranges)[1], 1, ranges->size(), *block);
  block->sequence_number(m.sequence_number + 1);
  auto mixed = assembler.Add(*block, kWriterA);
  ASSERT_TRUE(mixed.has_value() && !mixed->has_value());
  EXPECT_EQ(assembler.pending(), 0u);
  // The writer is heard again from its next batch on.
  auto done = Send(m, assembler, kWriterA);
  ASSERT_TRUE(done.has_value() && done->has_value());
  ExpectSameBatch(**done, m);
}

TEST(TransitionBlocksTest, PlanningRefusesWhatNoBlockHolds) {
  BatchMessage long_id = Episodes(1, 3);
  long_id.run_id = std::string(65, 'r');
  auto refused = PlanBlocks(long_id);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code(), ErrorCode::kInvalidArgument);
  BatchMessage wide{.run_id = "r", .batch = TransitionBatch(60000, 1, 1)};
  const std::vector<double> s(60000, 0.0), a{0};
  wide.batch.Append(s, a, s, 0, DoneFlag::kTerminal, 0, 0);
  auto too_wide = PlanBlocks(wide);
  ASSERT_FALSE(too_wide.has_value());
  EXPECT_EQ(too_wide.error().code(), ErrorCode::kOutOfRange);
}

}  // namespace
}  // namespace remps
