#include "learner/sampling/in_process_sampler.h"

#include <gtest/gtest.h>

#include <vector>

#include "common/base/status_matchers.h"
#include "common/cmdp/cartpole.h"
#include "common/policy/linear_softmax_policy.h"

namespace remps {
namespace {

bool Identical(const TransitionBatch& a, const TransitionBatch& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a.episode_id(i) != b.episode_id(i) || a.reward(i) != b.reward(i) ||
        a.done(i) != b.done(i) || a.state(i)[2] != b.state(i)[2] ||
        a.next_state(i)[3] != b.next_state(i)[3] ||
        a.action(i)[0] != b.action(i)[0]) {
      return false;
    }
  }
  return true;
}

TEST(InProcessSamplerTest, SampleSetDoesNotDependOnTheThreadCount) {
  auto env = *CartPoleCmdp::Create({});
  auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  const std::vector<double> theta{0, 0, -3, -1, 0, 0, 0, 3, 1, 0};
  const std::vector<double> omega{9.0};
  TransitionBatch one(4, 1, 7'777), three(4, 1, 7'777), single(4, 1, 7'777);
  auto s1 = *InProcessSampler::Create(*env, *policy, 42, 1);
  auto s3 = *InProcessSampler::Create(*env, *policy, 42, 3);
  ASSERT_TRUE(s1->Collect(theta, omega, 5, one).has_value());
  ASSERT_TRUE(s3->Collect(theta, omega, 5, three).has_value());
  EXPECT_TRUE(Identical(one, three));
  // And it is what one rollout worker produces from the iteration's seed.
  auto worker = *RolloutWorker::Create(env->Clone(), policy->Clone());
  ASSERT_TRUE(worker.policy().SetParams(theta).has_value());
  ASSERT_TRUE(worker.env().Configure(omega).has_value());
  EXPECT_TRUE(worker.FillBatch(IterationSeed(42, 5), 0, single).has_value());
  EXPECT_TRUE(Identical(one, single));
  // Another iteration gives other samples.
  ASSERT_TRUE(s3->Collect(theta, omega, 6, three).has_value());
  EXPECT_FALSE(Identical(one, three));
  // Later collections claim episodes in blocks, sized by the last mean episode
  // length: the same set again.
  TransitionBatch again(4, 1, 7'777);
  ASSERT_TRUE(s3->Collect(theta, omega, 5, again).has_value());
  EXPECT_TRUE(Identical(one, again));
}

TEST(InProcessSamplerTest, StatsCountFinishedAndCutEpisodes) {
  auto env = *CartPoleCmdp::Create({.max_steps = 10});
  auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  auto sampler = *InProcessSampler::Create(*env, *policy, 1, 2);
  TransitionBatch batch(4, 1, 25);
  const auto stats =
      sampler->Collect(policy->params(), std::vector<double>{1.0}, 0, batch);
  ASSERT_TRUE(stats.has_value());
  // With a weak force the pole never falls within 10 steps: 2 finished episodes
  // and one cut after 5 transitions.
  EXPECT_EQ(stats->transitions, 25u);
  EXPECT_EQ(stats->episodes, 3u);
  EXPECT_EQ(stats->finished_episodes, 2u);
  EXPECT_DOUBLE_EQ(stats->length_mean, 10.0);
  EXPECT_EQ(batch.done(24), DoneFlag::kBudgetCut);
}

TEST(InProcessSamplerTest, AnEpisodeLimitGivesThatManyWholeEpisodes) {
  auto env = *CartPoleCmdp::Create({.max_steps = 50});
  auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  // Capacity for every episode in full, as the runner sizes it.
  TransitionBatch limited(4, 1, 7 * 50);
  for (int threads : {1, 2}) {
    auto sampler = *InProcessSampler::Create(*env, *policy, 3, threads, 7);
    const auto stats = sampler->Collect(policy->params(),
                                        std::vector<double>{10.0}, 0, limited);
    ASSERT_TRUE(stats.has_value());
    EXPECT_EQ(stats->episodes, 7u);
    EXPECT_EQ(stats->finished_episodes, 7u);
    EXPECT_LT(stats->transitions, 7u * 50u);
    EXPECT_EQ(limited.episode_id(limited.size() - 1), 6u);
  }
  // The same episodes as a transition budget that ends where they end.
  auto unlimited = *InProcessSampler::Create(*env, *policy, 3, 1);
  TransitionBatch same(4, 1, limited.size());
  ASSERT_TRUE(
      unlimited->Collect(policy->params(), std::vector<double>{10.0}, 0, same)
          .has_value());
  EXPECT_TRUE(Identical(limited, same));
}

TEST(InProcessSamplerTest, InvalidParametersAreRejected) {
  auto env = *CartPoleCmdp::Create({});
  auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  EXPECT_THAT(InProcessSampler::Create(*env, *policy, 1, 0),
              HasError(ErrorCode::kInvalidArgument));
  auto sampler = *InProcessSampler::Create(*env, *policy, 1, 1);
  TransitionBatch batch(4, 1, 10);
  EXPECT_THAT(
      sampler->Collect(policy->params(), std::vector<double>{40.0}, 0, batch),
      HasError(ErrorCode::kOutOfRange));
  EXPECT_THAT(sampler->Collect(std::vector<double>(3, 0.0),
                               std::vector<double>{4.0}, 0, batch),
              HasError(ErrorCode::kInvalidArgument));
}

}  // namespace
}  // namespace remps
