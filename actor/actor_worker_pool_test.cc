#include "actor/actor_worker_pool.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>
#include <vector>

#include "actor/actor_test_config.h"
#include "common/config/experiment_config.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

config::ExperimentConfig ChainConfig() { return ChainTestConfig("pool"); }

ParameterMessage Parameters(uint64_t version, double theta) {
  return {.run_id = "run", .version = version, .theta = {theta}};
}
ConfigurationMessage Configuration(uint64_t version, double omega) {
  return {.run_id = "run",
          .version = version,
          .omega = {omega},
          .outcome = ConfigurationMessage::Outcome::kApplied};
}
AssignmentMessage Assignment(uint64_t version, uint64_t episode) {
  return {.run_id = "run",
          .actor_id = 3,
          .iteration = version,
          .policy_version = version,
          .configuration_version = version,
          .episode_ids = {episode}};
}

// What one core makes of the assignment, alone.
std::vector<float> Rewards(const AssignmentMessage& a, double theta,
                           double omega) {
  auto core = *ActorCore::Create(ChainConfig(), "run", 3);
  EXPECT_TRUE(core->SetParameters(Parameters(a.policy_version, theta)));
  EXPECT_TRUE(
      core->SetConfiguration(Configuration(a.configuration_version, omega)));
  BatchMessage out;
  EXPECT_TRUE(core->Run(a, out));
  const auto rewards = out.batch.columns().rewards;
  return {rewards.begin(), rewards.end()};
}

// Holds every worker inside `done` until `expected` of them are there at
// once (or 30 s pass), recording each batch's rewards by episode; with
// `hold`, they then stay there until Release() (or 30 s more).
struct Rendezvous {
  std::mutex mutex;
  std::condition_variable cv;
  int expected = 0, arrived = 0;
  bool hold = false;
  bool all_met = false, released = false;
  std::map<uint64_t, std::vector<float>> rewards;

  void Arrive(const AssignmentMessage& a, BatchMessage& batch,
              const Status& ran) {
    std::unique_lock lock(mutex);
    EXPECT_TRUE(ran) << ran.error().message();
    const auto r = batch.batch.columns().rewards;
    rewards[a.episode_ids[0]] = {r.begin(), r.end()};
    ++arrived;
    cv.notify_all();
    if (cv.wait_for(lock, 30s, [&] { return arrived >= expected; }))
      all_met = true;
    if (hold) cv.wait_for(lock, 30s, [&] { return released; });
  }
  // Waits (bounded) until `expected` workers are inside, then lets them go.
  bool AllArrived() {
    std::unique_lock lock(mutex);
    return cv.wait_for(lock, 30s, [&] { return arrived >= expected; });
  }
  void Release() {
    {
      const std::lock_guard lock(mutex);
      released = true;
    }
    cv.notify_all();
  }
};

TEST(ActorWorkerPoolTest, FourWorkersRunFourAssignmentsAtOnce) {
  Rendezvous rendezvous{.expected = 4, .hold = true};
  auto pool = ActorWorkerPool::Create(
      4, [] { return ActorCore::Create(ChainConfig(), "run", 3); },
      [&](const AssignmentMessage& a, BatchMessage& batch, const Status& ran,
          double) { rendezvous.Arrive(a, batch, ran); });
  ASSERT_TRUE(pool) << pool.error().message();
  for (uint64_t e = 0; e < 4; ++e) {
    EXPECT_TRUE((*pool)->TryStart(Assignment(1, e), Parameters(1, 0.2),
                                  Configuration(1, 0.8)));
  }
  // All four are held in `done` until released: none is idle.
  EXPECT_TRUE(rendezvous.AllArrived());
  EXPECT_FALSE((*pool)->TryStart(Assignment(1, 9), Parameters(1, 0.2),
                                 Configuration(1, 0.8)));
  rendezvous.Release();
  pool->reset();  // joins the workers once their assignments are done
  EXPECT_TRUE(rendezvous.all_met) << "the four assignments did not overlap";
  for (uint64_t e = 0; e < 4; ++e)
    EXPECT_EQ(rendezvous.rewards[e], Rewards(Assignment(1, e), 0.2, 0.8))
        << "episode " << e;
}

TEST(ActorWorkerPoolTest, EachAssignmentRunsUnderItsOwnVersions) {
  Rendezvous rendezvous{.expected = 1};
  // One worker: its core switches from version 1 to version 2.
  auto pool = *ActorWorkerPool::Create(
      1, [] { return ActorCore::Create(ChainConfig(), "run", 3); },
      [&](const AssignmentMessage& a, BatchMessage& batch, const Status& ran,
          double) { rendezvous.Arrive(a, batch, ran); });
  // Episode 0 under version 1, then episode 1 under version 2 (another θ and
  // ω).
  ASSERT_TRUE(pool->TryStart(Assignment(1, 0), Parameters(1, 0.2),
                             Configuration(1, 0.8)));
  pool->WaitForIdle(30s);
  EXPECT_EQ(pool->busy(), 0);
  ASSERT_TRUE(pool->TryStart(Assignment(2, 1), Parameters(2, 0.7),
                             Configuration(2, 0.3)));
  pool.reset();
  EXPECT_EQ(rendezvous.rewards[0], Rewards(Assignment(1, 0), 0.2, 0.8));
  EXPECT_EQ(rendezvous.rewards[1], Rewards(Assignment(2, 1), 0.7, 0.3));
}

TEST(ActorWorkerPoolTest, ABadLayoutOrAFailingCoreIsRefused) {
  const auto make = [] { return ActorCore::Create(ChainConfig(), "run", 3); };
  EXPECT_FALSE(ActorWorkerPool::Create(0, make, nullptr));
  const auto failing = ActorWorkerPool::Create(
      3,
      []() -> Result<std::unique_ptr<ActorCore>> {
        return InvalidArgumentError("no environment");
      },
      nullptr);
  ASSERT_FALSE(failing);
  EXPECT_EQ(failing.error().message(), "no environment");
}

}  // namespace
}  // namespace remps
