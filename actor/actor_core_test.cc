#include "actor/actor_core.h"

#include <gtest/gtest.h>

#include "actor/actor_test_config.h"
#include "common/config/experiment_config.h"
#include "common/registry/registry.h"

namespace remps {
namespace {

config::ExperimentConfig ChainConfig() { return ChainTestConfig("actor"); }

std::unique_ptr<ActorCore> ReadyCore(uint64_t version) {
  auto core = *ActorCore::Create(ChainConfig(), "run", 3);
  EXPECT_TRUE(core->SetParameters(
      {.run_id = "run", .version = version, .theta = {0.2}}));
  EXPECT_TRUE(core->SetConfiguration(
      {.run_id = "run",
       .version = version,
       .omega = {0.8},
       .outcome = ConfigurationMessage::Outcome::kApplied}));
  return core;
}

TEST(ActorCoreTest, AnAssignmentGivesTheEpisodesTheInProcessSamplerWould) {
  auto core = ReadyCore(2);
  const AssignmentMessage assignment{.run_id = "run",
                                     .actor_id = 3,
                                     .iteration = 2,
                                     .policy_version = 2,
                                     .configuration_version = 2,
                                     .episode_ids = {4, 5}};
  BatchMessage out;
  ASSERT_TRUE(core->Run(assignment, out));
  EXPECT_EQ(out.actor_id, 3u);
  EXPECT_EQ(out.policy_version, 2u);
  EXPECT_EQ(out.sequence_number, 0u);

  // The same episodes, simulated directly with the documented seeds.
  const auto config = ChainConfig();
  auto env = *MakeEnvironment(config.environment());
  auto policy = *MakePolicy(config.policy(), env->spec(), 5);
  RolloutWorker worker =
      *RolloutWorker::Create(std::move(env), std::move(policy));
  TransitionBatch expected(out.batch.state_dim(), out.batch.action_dim(),
                           out.batch.capacity());
  for (uint64_t e : {4u, 5u})
    EXPECT_TRUE(
        worker.RunEpisode(EpisodeSeed(IterationSeed(5, 2), e), e, expected)
            .has_value());
  ASSERT_EQ(out.batch.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(out.batch.reward(i), expected.reward(i));
    EXPECT_EQ(out.batch.episode_id(i), expected.episode_id(i));
  }
}

TEST(ActorCoreTest, StorageIsReusedAndSequenceNumbersGrow) {
  auto core = ReadyCore(0);
  const AssignmentMessage assignment{.run_id = "run", .episode_ids = {0}};
  BatchMessage out;
  ASSERT_TRUE(core->Run(assignment, out));
  const size_t first_size = out.batch.size();
  const float* storage = out.batch.columns().rewards.data();
  ASSERT_TRUE(core->Run(assignment, out));
  EXPECT_EQ(out.batch.columns().rewards.data(), storage);
  EXPECT_EQ(out.batch.size(), first_size);  // cleared, not appended to
  EXPECT_EQ(out.sequence_number, 1u);
}

TEST(ActorCoreTest, AssignmentsOfOtherVersionsAreRefused) {
  auto core = ReadyCore(1);
  BatchMessage out;
  EXPECT_FALSE(core->Run({.run_id = "run",
                          .policy_version = 2,
                          .configuration_version = 2,
                          .episode_ids = {0}},
                         out));
  EXPECT_FALSE(core->SetConfiguration(
      {.run_id = "run",
       .version = 2,
       .omega = {0.8},
       .outcome = ConfigurationMessage::Outcome::kProposed}));
}

TEST(ActorCoreTest, OlderVersionsNeverTakeTheActorBack) {
  auto core = ReadyCore(4);
  EXPECT_FALSE(
      core->SetParameters({.run_id = "run", .version = 3, .theta = {0.9}}));
  EXPECT_FALSE(core->SetConfiguration(
      {.run_id = "run",
       .version = 3,
       .omega = {0.1},
       .outcome = ConfigurationMessage::Outcome::kApplied}));
  EXPECT_EQ(core->policy_version(), 4u);
  EXPECT_EQ(core->configuration_version(), 4u);
  // The same version again (a learner resumed from its checkpoint) is fine.
  EXPECT_TRUE(
      core->SetParameters({.run_id = "run", .version = 4, .theta = {0.2}}));
}

}  // namespace
}  // namespace remps
