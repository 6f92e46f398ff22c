#include "learner/sampling/step_watchdog.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <future>
#include <memory>
#include <mutex>
#include <vector>

#include "common/cmdp/cartpole.h"
#include "common/policy/linear_softmax_policy.h"
#include "learner/sampling/in_process_sampler.h"

namespace remps {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

// Bounds the tests' waits; the watchdog's limits are far shorter.
constexpr auto kPatience = 60s;

TEST(StepWatchdogTest, AnArmedCollectionThatStopsSteppingIsReportedOnce) {
  std::promise<std::string> reported;
  int calls = 0;
  StepWatchdog watchdog(
      2, 30ms,
      [&](const std::string& message) {
        if (calls++ == 0) reported.set_value(message);
      },
      5ms);
  watchdog.counter(1)->store(41);  // steps before the arming are no stall
  watchdog.Arm("iteration 7");
  auto message = reported.get_future();
  ASSERT_EQ(message.wait_for(kPatience), std::future_status::ready);
  EXPECT_THAT(message.get(), HasSubstr("no environment step completed"));
  watchdog.Disarm();
  EXPECT_EQ(calls, 1);
}

TEST(StepWatchdogTest, EachArmingIsWatchedAnew) {
  std::mutex mutex;
  std::vector<std::string> messages;
  std::promise<void> second;
  StepWatchdog watchdog(
      1, 20ms,
      [&](const std::string& message) {
        std::lock_guard lock(mutex);
        messages.push_back(message);
        if (messages.size() == 2) second.set_value();
      },
      5ms);
  watchdog.Arm("iteration 1");
  while ([&] {
    std::lock_guard lock(mutex);
    return messages.empty();
  }()) {
    std::this_thread::yield();
  }
  watchdog.Arm("iteration 2");
  ASSERT_EQ(second.get_future().wait_for(kPatience), std::future_status::ready);
  std::lock_guard lock(mutex);
  EXPECT_THAT(messages[0], HasSubstr("in iteration 1 "));
  EXPECT_THAT(messages[1], HasSubstr("in iteration 2 "));
}

// A cart-pole whose first step hangs until it is released.
class HangingCartPole final : public ConfMdp {
 public:
  struct Gate {
    std::mutex mutex;
    std::condition_variable opened;
    bool open = false;
    void Open() {
      {
        std::lock_guard lock(mutex);
        open = true;
      }
      opened.notify_all();
    }
  };
  HangingCartPole(std::unique_ptr<ConfMdp> inner, std::shared_ptr<Gate> gate)
      : inner_(std::move(inner)), gate_(std::move(gate)) {}
  const EnvSpec& spec() const override { return inner_->spec(); }
  Status Configure(std::span<const double> omega) override {
    return inner_->Configure(omega);
  }
  std::span<const double> configuration() const override {
    return inner_->configuration();
  }
  void Reset(Rng& rng, std::span<double> observation) override {
    inner_->Reset(rng, observation);
  }
  StepOutcome Step(std::span<const double> action, Rng& rng,
                   std::span<double> next) override {
    std::unique_lock lock(gate_->mutex);
    gate_->opened.wait(lock, [&] { return gate_->open; });
    return inner_->Step(action, rng, next);
  }
  bool episode_running() const override { return inner_->episode_running(); }
  std::unique_ptr<ConfMdp> Clone() const override {
    return std::make_unique<HangingCartPole>(inner_->Clone(), gate_);
  }

 private:
  std::unique_ptr<ConfMdp> inner_;
  std::shared_ptr<Gate> gate_;
};

// An in-process collection whose environment hangs is reported (by default
// the process would end there); released, the collection completes.
TEST(StepWatchdogTest, AnInProcessCollectionWithAHungStepIsReported) {
  auto gate = std::make_shared<HangingCartPole::Gate>();
  HangingCartPole env(*CartPoleCmdp::Create({.max_steps = 10}), gate);
  auto policy = *LinearSoftmaxPolicy::Create(4, 2);
  std::string reported;
  auto sampler = InProcessSampler::Create(
      env, *policy, 1, 2, 0,
      {.limit = 20ms, .on_stall = [&](const std::string& message) {
         reported = message;
         gate->Open();
       }});
  ASSERT_TRUE(sampler.has_value()) << sampler.error().message();
  TransitionBatch batch(4, 1, 40);
  ASSERT_TRUE(
      (*sampler)
          ->Collect(policy->params(), std::vector<double>{1.0}, 9, batch)
          .has_value());
  EXPECT_THAT(reported, HasSubstr("in iteration 9 "));
  EXPECT_TRUE(batch.full());
}

TEST(StepWatchdogDeathTest, ByDefaultAStallEndsTheProcessWithTheMessage) {
  EXPECT_EXIT(
      {
        StepWatchdog watchdog(1, 10ms, StepWatchdog::ExitOnStall, 2ms);
        watchdog.Arm("iteration 4");
        std::promise<void>().get_future().wait();  // until the watchdog ends it
      },
      ::testing::ExitedWithCode(kExitStalled),
      "remps: no environment step completed .* in iteration 4");
}

}  // namespace
}  // namespace remps
