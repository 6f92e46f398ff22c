#include "common/rollout/rollout.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/cmdp/cartpole.h"
#include "common/cmdp/chain.h"
#include "common/policy/chain_policy.h"
#include "common/policy/linear_softmax_policy.h"

namespace remps {
namespace {

RolloutWorker CartPoleWorker() {
  auto env = *CartPoleCmdp::Create({});
  EXPECT_TRUE(env->Configure(std::vector<double>{8.0}).has_value());
  return *RolloutWorker::Create(std::move(env),
                                *LinearSoftmaxPolicy::Create(4, 2));
}

bool SameBatch(const TransitionBatch& a, const TransitionBatch& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    for (int k = 0; k < a.state_dim(); ++k) {
      if (a.state(i)[k] != b.state(i)[k] ||
          a.next_state(i)[k] != b.next_state(i)[k]) {
        return false;
      }
    }
    if (a.action(i)[0] != b.action(i)[0] || a.reward(i) != b.reward(i) ||
        a.done(i) != b.done(i) || a.episode_id(i) != b.episode_id(i) ||
        a.behaviour_log_prob(i) != b.behaviour_log_prob(i)) {
      return false;
    }
  }
  return true;
}

// The chain, simulated "elsewhere": the call that makes step `fail_at` of
// episode `fail_episode` (counting Reset() calls) fails, as an environment in
// another process does when its simulator stops answering.
class FailingChain final : public ConfMdp {
 public:
  FailingChain(int fail_episode, int fail_at)
      : inner_(*ChainCmdp::Create({.episode_length = 10})),
        fail_episode_(fail_episode),
        fail_at_(fail_at) {}
  const EnvSpec& spec() const override { return inner_->spec(); }
  Status Configure(std::span<const double> omega) override {
    return inner_->Configure(omega);
  }
  std::span<const double> configuration() const override {
    return inner_->configuration();
  }
  void Reset(Rng& rng, std::span<double> observation) override {
    ++episode_;
    steps_ = 0;
    inner_->Reset(rng, observation);
  }
  StepOutcome Step(std::span<const double> action, Rng& rng,
                   std::span<double> observation) override {
    if (episode_ == fail_episode_ && ++steps_ == fail_at_) {
      failed_ = true;
      return {.reward = 0, .kind = StepKind::kTimeLimit};
    }
    return inner_->Step(action, rng, observation);
  }
  bool episode_running() const override {
    return !failed_ && inner_->episode_running();
  }
  std::unique_ptr<ConfMdp> Clone() const override { return nullptr; }
  Status status() const override {
    if (failed_) return MakeError(ErrorCode::kDeadlineExceeded, "no reply");
    return OkStatus();
  }

 private:
  std::unique_ptr<ChainCmdp> inner_;
  int fail_episode_, fail_at_, episode_ = -1, steps_ = 0;
  bool failed_ = false;
};

TEST(RolloutTest, AFailedEpisodeLeavesNoTransitionsAndNamesItself) {
  RolloutWorker worker = *RolloutWorker::Create(
      std::make_unique<FailingChain>(2, 4), *ChainPolicy::Create(2, 0.5));
  TransitionBatch batch(2, 1, 100);
  const Result<RolloutStats> stats = worker.FillBatch(1, 0, batch);
  ASSERT_FALSE(stats.has_value());
  EXPECT_EQ(stats.error().code(), ErrorCode::kDeadlineExceeded);
  EXPECT_NE(stats.error().message().find("episode 2"), std::string::npos)
      << stats.error().message();
  // Episodes 0 and 1 (10 steps each) stay; episode 2's 3 good steps do not.
  ASSERT_EQ(batch.size(), 20u);
  EXPECT_EQ(batch.episode_id(19), 1u);
  EXPECT_EQ(batch.done(19), DoneFlag::kTimeLimit);
}

TEST(RolloutTest, SameSeedSameTrajectoryDifferentSeedDifferent) {
  RolloutWorker worker = CartPoleWorker();
  TransitionBatch a(4, 1, 5000), b(4, 1, 5000), c(4, 1, 5000);
  EXPECT_TRUE(worker.FillBatch(7, 0, a).has_value());
  EXPECT_TRUE(worker.FillBatch(7, 0, b).has_value());
  EXPECT_TRUE(worker.FillBatch(8, 0, c).has_value());
  EXPECT_TRUE(SameBatch(a, b));
  EXPECT_FALSE(SameBatch(a, c));
}

TEST(RolloutTest, AnEpisodeDoesNotDependOnWhatRanBefore) {
  // Episode 3 simulated on its own equals episode 3 inside a longer fill: the
  // property that lets several actors share one sample set reproducibly.
  RolloutWorker worker = CartPoleWorker();
  TransitionBatch all(4, 1, 20'000);
  EXPECT_TRUE(worker.FillBatch(11, 0, all).has_value());
  TransitionBatch alone(4, 1, 20'000);
  RolloutWorker other = CartPoleWorker();
  EXPECT_TRUE(other.RunEpisode(EpisodeSeed(11, 3), 3, alone).has_value());
  size_t first = 0;
  while (all.episode_id(first) != 3) ++first;
  ASSERT_GT(alone.size(), 0u);
  for (size_t i = 0; i < alone.size(); ++i) {
    EXPECT_EQ(all.episode_id(first + i), 3u);
    EXPECT_EQ(all.state(first + i)[2], alone.state(i)[2]);
    EXPECT_EQ(all.reward(first + i), alone.reward(i));
  }
}

TEST(RolloutTest, EpisodeBoundariesAndBudgetCutAreRecorded) {
  auto env = *ChainCmdp::Create({.episode_length = 10});
  RolloutWorker worker =
      *RolloutWorker::Create(std::move(env), *ChainPolicy::Create(2, 0.5));
  TransitionBatch batch(2, 1, 25);
  const RolloutStats stats = *worker.FillBatch(1, 0, batch);
  EXPECT_EQ(stats.transitions, 25u);
  EXPECT_EQ(stats.episodes_started, 3u);
  EXPECT_EQ(stats.episodes_finished, 2u);
  EXPECT_EQ(batch.done(9), DoneFlag::kTimeLimit);
  EXPECT_EQ(batch.done(19), DoneFlag::kTimeLimit);
  EXPECT_EQ(batch.done(24), DoneFlag::kBudgetCut);
  EXPECT_EQ(batch.done(0), DoneFlag::kRunning);
  EXPECT_EQ(batch.episode_id(10), 1u);
  EXPECT_EQ(batch.episode_id(24), 2u);
  // Each step's next state is the following step's state within an episode.
  for (size_t i = 0; i + 1 < batch.size(); ++i) {
    if (batch.done(i) != DoneFlag::kRunning) continue;
    EXPECT_EQ(batch.next_state(i)[1], batch.state(i + 1)[1]);
  }
}

TEST(RolloutTest, RecordedLogProbIsThePolicysLogProb) {
  RolloutWorker worker = CartPoleWorker();
  std::vector<double> theta{0.5, -1, 2, 0.3, 0.1, 0, 1, -2, 0.4, 0};
  ASSERT_TRUE(worker.policy().SetParams(theta).has_value());
  TransitionBatch batch(4, 1, 1000);
  EXPECT_TRUE(worker.FillBatch(3, 0, batch).has_value());
  for (size_t i = 0; i < batch.size(); i += 37) {
    const std::vector<double> s(batch.state(i).begin(), batch.state(i).end());
    const std::vector<double> a{batch.action(i)[0]};
    EXPECT_NEAR(batch.behaviour_log_prob(i), worker.policy().LogProb(s, a),
                1e-5);
  }
}

TEST(RolloutTest, MismatchedPolicyIsRejected) {
  auto env = *CartPoleCmdp::Create({});
  const auto worker =
      RolloutWorker::Create(std::move(env), *LinearSoftmaxPolicy::Create(3, 2));
  ASSERT_FALSE(worker.has_value());
  EXPECT_NE(worker.error().message().find("3-dimensional states"),
            std::string::npos);
}

TEST(TransitionBatchTest, AppendRangeCopiesEveryColumnOfTheRange) {
  TransitionBatch from(2, 1, 4);
  for (int i = 0; i < 4; ++i) {
    const double s[] = {1.0 * i, 10.0 * i}, a[] = {0.5 * i},
                 next[] = {2.0 * i, 20.0 * i};
    from.Append(s, a, next, 3.0 * i,
                i == 3 ? DoneFlag::kTerminal : DoneFlag::kRunning, 7 + i / 2,
                -0.1 * i);
  }
  TransitionBatch to(2, 1, 3);
  to.AppendRange(from, 1, 2);
  to.AppendRange(from, 3, 1);
  ASSERT_EQ(to.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    const size_t i = k + 1;
    EXPECT_EQ(to.state(k)[0], from.state(i)[0]);
    EXPECT_EQ(to.state(k)[1], from.state(i)[1]);
    EXPECT_EQ(to.next_state(k)[1], from.next_state(i)[1]);
    EXPECT_EQ(to.action(k)[0], from.action(i)[0]);
    EXPECT_EQ(to.reward(k), from.reward(i));
    EXPECT_EQ(to.done(k), from.done(i));
    EXPECT_EQ(to.episode_id(k), from.episode_id(i));
    EXPECT_EQ(to.behaviour_log_prob(k), from.behaviour_log_prob(i));
  }
  EXPECT_TRUE(to.full());
}

TEST(TransitionBatchTest, ColumnsViewOnlyTheStoredTransitions) {
  TransitionBatch batch(3, 2, 10);
  const double s[] = {1, 2, 3}, a[] = {4, 5}, next[] = {6, 7, 8};
  batch.Append(s, a, next, 9, DoneFlag::kTimeLimit, 11, -1);
  const TransitionColumns columns = batch.columns();
  EXPECT_EQ(columns.size, 1u);
  EXPECT_EQ(columns.states.size(), 3u);
  EXPECT_EQ(columns.actions.size(), 2u);
  EXPECT_EQ(columns.next_states[2], 8.0f);
  EXPECT_EQ(columns.episode_ids[0], 11u);
  EXPECT_EQ(columns.done[0], static_cast<uint8_t>(DoneFlag::kTimeLimit));
}

TEST(TransitionBatchTest, FromColumnsTakesOverConsistentColumnsOnly) {
  TransitionBatch::OwnedColumns columns{.states = {1, 2, 3, 4},
                                        .actions = {0, 1},
                                        .next_states = {5, 6, 7, 8},
                                        .rewards = {0.5f, 1.5f},
                                        .log_probs = {-0.1f, -0.2f},
                                        .done = {0, 1},
                                        .episode_ids = {3, 3}};
  const float* states = columns.states.data();
  const auto batch = TransitionBatch::FromColumns(2, 1, std::move(columns));
  ASSERT_TRUE(batch.has_value());
  EXPECT_EQ(batch->size(), 2u);
  EXPECT_TRUE(batch->full());
  EXPECT_EQ(batch->columns().states.data(), states);  // moved, not copied
  EXPECT_EQ(batch->next_state(1)[1], 8.0f);
  EXPECT_EQ(batch->done(1), DoneFlag::kTerminal);
  EXPECT_FALSE(TransitionBatch::FromColumns(3, 1,
                                            {.states = {1, 2},
                                             .actions = {0},
                                             .next_states = {1, 2},
                                             .rewards = {1},
                                             .log_probs = {0},
                                             .done = {1},
                                             .episode_ids = {0}})
                   .has_value());
  EXPECT_FALSE(TransitionBatch::FromColumns(1, 1, {}).has_value());
}

TEST(TransitionBatchTest, ReleaseColumnsHandsTheStorageBackAndEmptiesTheBatch) {
  TransitionBatch batch(2, 1, 3);
  const std::vector<double> s{1, 2}, a{1}, s_next{3, 4};
  batch.Append(s, a, s_next, 0.5, DoneFlag::kRunning, 7, -0.5);
  const float* states = batch.columns().states.data();
  TransitionBatch::OwnedColumns columns = std::move(batch).ReleaseColumns();
  EXPECT_EQ(columns.states.data(), states);  // the same storage
  EXPECT_EQ(columns.states.size(), 6u);      // capacity 3 × state dim 2
  EXPECT_EQ(columns.states[1], 2.0f);
  EXPECT_EQ(columns.episode_ids.size(), 3u);
  EXPECT_EQ(batch.size(), 0u);
  EXPECT_EQ(batch.capacity(), 0u);
  EXPECT_TRUE(batch.columns().states.empty());
}

}  // namespace
}  // namespace remps

namespace remps {
namespace {

// Appending beyond the capacity, or ranges of other dimensions, is a bug
// that must stop the process rather than write past the columns.
TEST(TransitionBatchDeathTest, AppendingBeyondTheCapacityDies) {
  TransitionBatch from(2, 1, 3);
  for (int i = 0; i < 3; ++i)
    from.Append(std::vector<double>{0, 1}, std::vector<double>{0},
                std::vector<double>{1, 0}, 1, DoneFlag::kRunning, 0, -0.5);
  TransitionBatch small(2, 1, 2);
  EXPECT_DEATH(small.AppendRange(from, 0, 3), "size_ \\+ n <= capacity_");
  TransitionBatch other_dims(3, 1, 8);
  EXPECT_DEATH(other_dims.AppendRange(from, 0, 1),
               "from.state_dim_ == state_dim_");
  TransitionBatch big(2, 1, 8);
  EXPECT_DEATH(big.AppendRange(from, 2, 2), "begin \\+ count <= from.size_");
}

TEST(TransitionBatchDeathTest, ABatchWithoutDimensionsDies) {
  EXPECT_DEATH(TransitionBatch(0, 1, 4), "state_dim > 0 && action_dim > 0");
}

}  // namespace
}  // namespace remps
