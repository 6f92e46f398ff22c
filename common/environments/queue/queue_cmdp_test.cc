#include "common/environments/queue/queue_cmdp.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace remps {
namespace {

std::unique_ptr<QueueCmdp> Queue(QueueParams params = {}) {
  auto made = QueueCmdp::Create(params);
  EXPECT_TRUE(made) << made.error().message();
  return std::move(*made);
}

TEST(QueueCmdpTest, FollowsItsEquationStepByStep) {
  QueueParams params{.arrival_rate = 1.0,
                     .capacity = 3.0,
                     .holding_cost = 0.5,
                     .service_noise_std = 0.1,
                     .episode_length = 10};
  auto queue = Queue(params);
  ASSERT_TRUE(queue->Configure(std::vector<double>{0.4}));
  Rng rng(7), mirror(7);
  double q = -1;
  queue->Reset(rng, {&q, 1});
  EXPECT_EQ(q, 0.0);
  double expected = 0;
  const int actions[] = {1, 1, 0, 1, 1, 1, 1, 1, 0, 1};
  for (int t = 0; t < 10; ++t) {
    const double a = actions[t];
    const StepOutcome out = queue->Step({&a, 1}, rng, {&q, 1});
    expected =
        std::clamp(expected + a - (0.4 + 0.1 * mirror.Normal()), 0.0, 3.0);
    EXPECT_DOUBLE_EQ(q, expected) << "step " << t;
    EXPECT_DOUBLE_EQ(out.reward, a - 0.5 * expected) << "step " << t;
    EXPECT_EQ(out.kind, t == 9 ? StepKind::kTimeLimit : StepKind::kRunning);
  }
  EXPECT_FALSE(queue->episode_running());
  EXPECT_EQ(q, 3.0);  // admitting faster than it serves fills the queue
}

TEST(QueueCmdpTest, RefusesAServiceRateOutsideItsRange) {
  auto queue = Queue();
  EXPECT_EQ(queue->configuration()[0], 0.5);
  EXPECT_FALSE(queue->Configure(std::vector<double>{1.6}));
  EXPECT_FALSE(queue->Configure(std::vector<double>{0.1}));
  EXPECT_FALSE(queue->Configure(std::vector<double>{0.5, 0.5}));
  EXPECT_EQ(queue->configuration()[0], 0.5);
  EXPECT_TRUE(queue->Configure(std::vector<double>{1.5}));
}

TEST(QueueCmdpTest, ADefaultOutsideANarrowRangeIsClampedIntoIt) {
  auto queue = Queue({.min_service_rate = 0.8, .max_service_rate = 1.2});
  EXPECT_EQ(queue->spec().configuration_space.default_value[0], 0.8);
  EXPECT_FALSE(
      QueueCmdp::Create({.min_service_rate = 1.0, .max_service_rate = 1.0}));
  EXPECT_FALSE(QueueCmdp::Create({.episode_length = 0}));
}

TEST(QueueCmdpTest, AClonePlaysTheSameEpisodeFromTheSameSeed) {
  auto queue = Queue();
  ASSERT_TRUE(queue->Configure(std::vector<double>{0.9}));
  std::unique_ptr<ConfMdp> clone = queue->Clone();
  Rng a(3), b(3);
  double qa, qb;
  queue->Reset(a, {&qa, 1});
  clone->Reset(b, {&qb, 1});
  for (int t = 0; t < 100; ++t) {
    const double action = t % 3 == 0 ? 0 : 1;
    const StepOutcome oa = queue->Step({&action, 1}, a, {&qa, 1});
    const StepOutcome ob = clone->Step({&action, 1}, b, {&qb, 1});
    ASSERT_EQ(qa, qb);
    ASSERT_EQ(oa.reward, ob.reward);
  }
}

}  // namespace
}  // namespace remps
