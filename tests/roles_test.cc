// The roles of a distributed run — learner (its distributed sampler), actors
// and configurator — connected by an in-process bus and stepped in turn from
// this thread under a manual clock: every fault the runtime handles is played
// out deterministically, without processes, and every collection is checked
// against the in-process sampler's sample set for the same (θ, ω, k).

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <set>

#include "actor/actor_role.h"
#include "common/base/status_matchers.h"
#include "common/config/experiment_config.h"
#include "common/environment_registry/environment_registry.h"
#include "common/registry/registry.h"
#include "common/transport/in_process_bus.h"
#include "configurator/configurator_role.h"
#include "learner/sampling/distributed_sampler.h"
#include "learner/sampling/in_process_sampler.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

constexpr char kRun[] = "role-test";
constexpr size_t kBudget = 6000;

config::ExperimentConfig CartPoleConfig() {
  auto config = ParseExperimentConfig(R"pb(
                                        name: "roles"
                                        environment {
                                          cartpole {}
                                          initial_omega: 8
                                        }
                                        policy { linear_softmax {} }
                                        algorithm { remps {} }
                                        seed: 11
                                      )pb",
                                      "test");
  EXPECT_TRUE(config.has_value()) << config.error().message();
  return *config;
}

// The in-process sampler's set for iteration `k` under (θ, ω).
TransitionBatch Reference(const config::ExperimentConfig& config,
                          const std::vector<double>& theta,
                          const std::vector<double>& omega, uint64_t k) {
  auto env = *MakeEnvironment(config.environment());
  auto policy = *MakePolicy(config.policy(), env->spec(), config.seed());
  auto sampler = *InProcessSampler::Create(*env, *policy, config.seed(), 1);
  TransitionBatch out(env->spec().observation_space.dim(),
                      env->spec().action_space.dim(), kBudget);
  EXPECT_TRUE(sampler->Collect(theta, omega, k, out).has_value());
  return out;
}

void ExpectSameSamples(const TransitionBatch& a, const TransitionBatch& b) {
  ASSERT_EQ(a.size(), b.size());
  const TransitionColumns x = a.columns(), y = b.columns();
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(x.episode_ids[i], y.episode_ids[i]) << "transition " << i;
    ASSERT_EQ(x.rewards[i], y.rewards[i]) << "transition " << i;
    ASSERT_EQ(x.done[i], y.done[i]) << "transition " << i;
    ASSERT_EQ(x.log_probs[i], y.log_probs[i]) << "transition " << i;
  }
  for (size_t i = 0; i < x.states.size(); ++i)
    ASSERT_EQ(x.states[i], y.states[i]) << "state value " << i;
}

// A learner, a configurator and actors on one in-process network.
class Roles : public ::testing::Test {
 protected:
  virtual config::ExperimentConfig Config() { return CartPoleConfig(); }

  void SetUp() override {
    config_ = Config();
    env_ = *MakeEnvironment(config_.environment());
    dir_ = std::filesystem::temp_directory_path() /
           ("remps_roles_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    learner_bus_ = network_.Connect();
    sampler_ = *DistributedSampler::Create(*learner_bus_, SamplerOptions(),
                                           env_->spec(), clock_);
    theta_.assign(
        (*MakePolicy(config_.policy(), env_->spec(), 1))->num_params(), 0.0);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  virtual DistributedSamplerOptions SamplerOptions() {
    return {.run_id = kRun, .accounting = accounting_};
  }

  void StartConfigurator(config::ConfiguratorConfig rules = {}) {
    configurator_bus_ = network_.Connect();
    auto policy =
        *MakeConfigurationPolicy(rules, env_->spec().configuration_space);
    auto history = *ConfigurationHistory::Open(dir_ / "configurations.csv");
    auto role =
        ConfiguratorRole::Create(*configurator_bus_, std::move(policy),
                                 std::move(history), ApprovalBox(dir_),
                                 {.run_id = kRun,
                                  .initial_omega = {8.0},
                                  .manual_approval = rules.manual_approval()},
                                 clock_);
    ASSERT_TRUE(role.has_value()) << role.error().message();
    configurator_ = std::move(*role);
  }
  void StopConfigurator() {
    configurator_.reset();
    configurator_bus_.reset();
  }

  // Adds an actor with `id` on a bus of its own; returns its index.
  size_t AddActor(uint32_t id) {
    actor_buses_.push_back(network_.Connect());
    auto core = *ActorCore::Create(config_, kRun, id);
    actors_.push_back(*ActorRole::Create(*actor_buses_.back(), std::move(core),
                                         {.run_id = kRun, .actor_id = id},
                                         clock_));
    return actors_.size() - 1;
  }
  void RemoveActor(size_t index) {
    silenced_.erase(actors_[index].get());
    paused_.erase(actors_[index].get());
    actors_[index].reset();
    actor_buses_[index].reset();
  }

  // One round of every live role; the clock moves on by `tick`.
  void Round(Clock::Duration tick = 10ms) {
    for (auto& actor : actors_) {
      if (!actor || silenced_.count(actor.get())) continue;
      actor->PublishReport();
      if (!paused_.count(actor.get())) {
        ASSERT_TRUE(actor->Step().has_value());
      }
    }
    if (configurator_) {
      ASSERT_TRUE(configurator_->Step().has_value());
    }
    clock_.Advance(tick);
  }

  // Collects iteration `k` under (theta_, omega), stepping the roles in turn
  // (bounded); `between` runs after each round.
  Result<SampleStats> Collect(
      uint64_t k, std::vector<double> omega = {8.0},
      const std::function<void(int round)>& between = [](int) {},
      Clock::Duration tick = 10ms) {
    out_ = TransitionBatch(env_->spec().observation_space.dim(),
                           env_->spec().action_space.dim(), kBudget);
    sampler_->Begin(theta_, omega, k, out_);
    for (int round = 0; round < 5000; ++round) {
      auto complete = sampler_->Advance();
      if (!complete) return std::unexpected(complete.error());
      if (*complete) return sampler_->Finish();
      Round(tick);
      between(round);
    }
    return MakeError(ErrorCode::kDeadlineExceeded,
                     "no sample set in 5000 rounds");
  }

  config::ExperimentConfig config_;
  std::unique_ptr<ConfMdp> env_;
  std::filesystem::path dir_;
  ManualClock clock_;
  InProcessNetwork network_;
  std::shared_ptr<BatchAccounting> accounting_ =
      std::make_shared<BatchAccounting>();
  std::unique_ptr<Bus> learner_bus_, configurator_bus_;
  std::unique_ptr<DistributedSampler> sampler_;
  std::unique_ptr<ConfiguratorRole> configurator_;
  std::vector<std::unique_ptr<Bus>> actor_buses_;
  std::vector<std::unique_ptr<ActorRole>> actors_;
  std::set<ActorRole*> silenced_;  // neither report nor step
  std::set<ActorRole*> paused_;    // report, but do not step
  std::vector<double> theta_;
  TransitionBatch out_{1, 1, 0};
};

TEST_F(Roles, TwoActorsCollectTheInProcessSampleSet) {
  StartConfigurator();
  AddActor(0);
  AddActor(1);
  const auto stats = Collect(0);
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
  ASSERT_TRUE(stats->transport.has_value());
  EXPECT_EQ(stats->transport->live_actors, 2u);
  EXPECT_GT(actors_[0]->Report().episodes, 0u);
  EXPECT_GT(actors_[1]->Report().episodes, 0u);
  EXPECT_EQ(accounting_->rejected_total(), 0u);
}

TEST_F(Roles, ASilentActorsWorkIsRedoneByTheOthers) {
  StartConfigurator();
  AddActor(0);
  const size_t quiet = AddActor(1);
  // Actor 1 goes silent after its first round: it never answers, never
  // reports again.
  const auto stats = Collect(0, {8.0}, [&](int round) {
    if (round == 0) silenced_.insert(actors_[quiet].get());
  });
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
  EXPECT_EQ(actors_[quiet]->Report().episodes, 0u);
  EXPECT_EQ(stats->transport->live_actors, 1u);
}

TEST_F(Roles, ARestartedActorIdRejoinsAndItsOldWorkIsRedone) {
  StartConfigurator();
  AddActor(0);
  const size_t first_life = AddActor(1);
  // Actor 1's process dies with work in flight; once it counts as silent, a
  // new process takes its id.
  size_t second_life = 0;
  const auto stats = Collect(0, {8.0}, [&](int round) {
    if (round != 1) return;
    RemoveActor(first_life);
    clock_.Advance(2s);  // the old process falls silent
    second_life = AddActor(1);
  });
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
  EXPECT_EQ(stats->transport->live_actors, 2u);
  EXPECT_EQ(accounting_->rejected[BatchRejection::kImpersonation], 0u);
  // The new process is actor 1 from now on.
  ASSERT_TRUE(Collect(1).has_value());
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 1));
  EXPECT_GT(actors_[second_life]->Report().episodes, 0u);
}

TEST_F(Roles, ASecondProcessUnderALiveActorIdIsToldToExit) {
  StartConfigurator();
  AddActor(0);
  const size_t original = AddActor(1);
  // A second process started with --actor-id 1 while the first runs on: it
  // hears actor 1's assignments too and works on them.
  std::optional<size_t> duplicate;
  std::optional<std::string> duplicate_stopped;
  const auto between = [&](int) {
    if (!duplicate) duplicate = AddActor(1);
    if (!duplicate_stopped && actors_[*duplicate]->StopReason()) {
      duplicate_stopped = actors_[*duplicate]->StopReason();
      RemoveActor(*duplicate);  // its process exits
    }
  };
  for (uint64_t k = 0; k < 4 && !duplicate_stopped; ++k) {
    const auto stats = Collect(k, {8.0}, between, 50ms);
    ASSERT_TRUE(stats.has_value()) << stats.error().message();
    ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, k));
  }
  ASSERT_TRUE(duplicate_stopped.has_value()) << "never told to exit";
  EXPECT_NE(duplicate_stopped->find("actor id 1 is used by another live "
                                    "process of run role-test"),
            std::string::npos)
      << *duplicate_stopped;
  EXPECT_FALSE(actors_[original]->StopReason().has_value());
  EXPECT_FALSE(actors_[0]->StopReason().has_value());
  // Whatever it sent was refused as an impersonation, and only that.
  EXPECT_EQ(accounting_->rejected_total(),
            accounting_->rejected[BatchRejection::kImpersonation]);
  // The run goes on with the first process as actor 1.
  const auto after = Collect(9);
  ASSERT_TRUE(after.has_value()) << after.error().message();
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 9));
  EXPECT_EQ(after->transport->live_actors, 2u);
  EXPECT_GT(actors_[original]->Report().episodes, 0u);
}

// Two actors started without ids ask under kUnassignedActorId: each gets an id
// of its own that no actor of the run holds, and the same one when it asks
// again; the run's work is untouched.
TEST_F(Roles, ActorsStartedWithoutAnIdAreGrantedFreeOnes) {
  StartConfigurator();
  AddActor(0);
  auto first = network_.Connect(), second = network_.Connect();
  auto first_grants = *first->SubscribeAssignments();
  auto second_grants = *second->SubscribeAssignments();
  auto first_asks = *first->PublishReports(),
       second_asks = *second->PublishReports();
  const ProcessReport ask{.run_id = kRun,
                          .role = ProcessReport::Role::kActor,
                          .process_id = kUnassignedActorId};
  std::vector<uint32_t> first_ids, second_ids;
  const auto take = [](auto& grants, const ParticipantId& self,
                       std::vector<uint32_t>& ids) {
    while (auto a = grants->Take())
      if (a->message && a->message->granted == self)
        ids.push_back(a->message->actor_id);
  };
  const auto stats = Collect(
      0, {8.0},
      [&](int) {
        ASSERT_TRUE(first_asks->Publish(ask).has_value());
        ASSERT_TRUE(second_asks->Publish(ask).has_value());
        take(first_grants, first->id(), first_ids);
        take(second_grants, second->id(), second_ids);
      },
      20ms);
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
  ASSERT_GE(first_ids.size(), 2u) << "asked more than once, granted each time";
  ASSERT_GE(second_ids.size(), 2u);
  const std::set<uint32_t> firsts(first_ids.begin(), first_ids.end()),
      seconds(second_ids.begin(), second_ids.end());
  EXPECT_EQ(firsts.size(), 1u) << "the same id every time";
  EXPECT_EQ(seconds.size(), 1u);
  EXPECT_NE(*firsts.begin(), *seconds.begin());
  EXPECT_NE(*firsts.begin(), 0u) << "actor 0 is taken";
  EXPECT_NE(*seconds.begin(), 0u);
  // Asking is not being an actor: only actor 0 is live.
  EXPECT_EQ(stats->transport->live_actors, 1u);
}

TEST_F(Roles, ALostAssignmentIsHandedToAnotherActor) {
  StartConfigurator();
  AddActor(0);
  // A participant that reports as actor 1 and takes assignments, but never
  // answers them (its assignments are lost).
  auto bus = network_.Connect();
  auto assignments = *bus->SubscribeAssignments();
  auto reports = *bus->PublishReports();
  size_t taken = 0;
  const auto stats = Collect(
      0, {8.0},
      [&](int) {
        ASSERT_TRUE(reports
                        ->Publish({.run_id = kRun,
                                   .role = ProcessReport::Role::kActor,
                                   .process_id = 1})
                        .has_value());
        while (auto a = assignments->Take()) taken += a->message->actor_id == 1;
      },
      100ms);
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  EXPECT_GT(taken, 0u);
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
  EXPECT_EQ(stats->transport->live_actors, 2u);  // still heard of
}

// Slow is not lost: an actor whose simulators keep stepping (its reported
// step count rises) keeps its assignments however long they take; once it
// stands still for the assignment timeout they are handed out again.
TEST_F(Roles, ASlowActorKeepsItsWorkWhileItStepsAndLosesItWhenItStops) {
  StartConfigurator();
  // The slow actor, played by the test: it reports and takes its
  // assignments, but answers none.
  auto bus = network_.Connect();
  auto assignments = *bus->SubscribeAssignments();
  auto reports = *bus->PublishReports();
  uint64_t steps = 0;
  std::vector<uint64_t> episodes;  // as assigned to it, in order
  const auto play = [&](bool stepping) {
    if (stepping) steps += 5;
    ASSERT_TRUE(reports
                    ->Publish({.run_id = kRun,
                               .role = ProcessReport::Role::kActor,
                               .process_id = 5,
                               .steps_simulated = steps})
                    .has_value());
    while (auto a = assignments->Take()) {
      if (a->message && a->message->actor_id == 5) {
        episodes.insert(episodes.end(), a->message->episode_ids.begin(),
                        a->message->episode_ids.end());
      }
    }
  };
  out_ = TransitionBatch(env_->spec().observation_space.dim(),
                         env_->spec().action_space.dim(), kBudget);
  const std::vector<double> omega = {8.0};
  sampler_->Begin(theta_, omega, 0, out_);
  // 30 s (six assignment timeouts) of stepping without a batch.
  for (int round = 0; round < 300; ++round) {
    const auto complete = sampler_->Advance();
    ASSERT_TRUE(complete.has_value()) << complete.error().message();
    ASSERT_FALSE(*complete);
    play(/*stepping=*/true);
    Round(100ms);
  }
  ASSERT_FALSE(episodes.empty());
  const std::set<uint64_t> distinct(episodes.begin(), episodes.end());
  EXPECT_EQ(distinct.size(), episodes.size())
      << "work was handed out again while its actor stepped";
  // It stands still: within the timeout and a little more, the same episodes
  // are handed out again (to it: it is the only actor).
  const size_t while_stepping = episodes.size();
  for (int round = 0; round < 80; ++round) {
    ASSERT_TRUE(sampler_->Advance().has_value());
    play(/*stepping=*/false);
    Round(100ms);
  }
  ASSERT_GT(episodes.size(), while_stepping);
  EXPECT_TRUE(distinct.count(episodes[while_stepping]))
      << "episode " << episodes[while_stepping] << " is new, not redone";
}

// A learner that waits longer than the actors' silence limit (here for an
// operator's approval) is still heard by them.
TEST_F(Roles, ActorsHearTheirLearnerThroughAWaitLongerThanTheirLimit) {
  config::ConfiguratorConfig rules;
  rules.set_manual_approval(true);
  StartConfigurator(rules);
  AddActor(0);
  out_ = TransitionBatch(env_->spec().observation_space.dim(),
                         env_->spec().action_space.dim(), kBudget);
  const std::vector<double> omega = {8.0};
  sampler_->Begin(theta_, omega, 0, out_);
  for (int round = 0; round < 90; ++round) {  // 90 s against a 60 s limit
    ASSERT_TRUE(sampler_->Advance().has_value());
    Round(1s);
    ASSERT_FALSE(actors_[0]->StopReason().has_value())
        << "at " << round << " s: " << *actors_[0]->StopReason();
  }
  ASSERT_TRUE(configurator_->awaiting_approval().has_value());
}

TEST_F(Roles, AnActorThatJoinsLateGetsTheLatestParametersAndWork) {
  StartConfigurator();
  AddActor(0);
  ASSERT_TRUE(Collect(0).has_value());
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
  const size_t late = AddActor(1);  // after parameters version 0 went out
  theta_[0] = 0.25;
  ASSERT_TRUE(Collect(1, {7.5}).has_value());
  ExpectSameSamples(out_, Reference(config_, theta_, {7.5}, 1));
  EXPECT_GT(actors_[late]->Report().episodes, 0u);
  EXPECT_EQ(actors_[late]->Report().policy_version, 1u);
}

TEST_F(Roles, WorkFinishedAfterItsIterationClosedIsCountedLateNotRejected) {
  StartConfigurator();
  AddActor(0);
  const size_t slow = AddActor(1);
  // Actor 1 reports but does not simulate during iteration 0: its
  // assignments time out and actor 0 redoes them.
  paused_.insert(actors_[slow].get());
  ASSERT_TRUE(Collect(0).has_value());
  // It then finishes one of them while iteration 1 begins.
  paused_.clear();
  const auto stats = Collect(1);
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 1));
  EXPECT_GT(accounting_->late, 0u);
  EXPECT_EQ(accounting_->rejected_total(), 0u);
  EXPECT_EQ(stats->transport->late_batches, accounting_->late);
}

TEST_F(Roles, BatchesOfAnotherVersionFromAStrangerAreRejected) {
  StartConfigurator();
  AddActor(0);
  auto rogue_bus = network_.Connect();
  auto rogue = *rogue_bus->PublishBatches();
  const auto stats = Collect(0, {8.0}, [&](int round) {
    if (round != 2) return;
    // Version 7 under an id nobody holds: from the future. Version 0 under
    // actor 0's id: an impersonation, whatever else it is.
    for (const uint64_t version : {uint64_t{7}, uint64_t{0}}) {
      BatchMessage m{.run_id = kRun,
                     .actor_id = version == 7 ? 5u : 0u,
                     .policy_version = version,
                     .configuration_version = version,
                     .sequence_number = 1000 + version,
                     .batch = TransitionBatch(4, 1, 1)};
      m.batch.Append(std::vector<double>(4, 0.0), std::vector<double>{0},
                     std::vector<double>(4, 0.0), 1, DoneFlag::kTerminal, 0,
                     -0.69);
      ASSERT_TRUE(rogue->Publish(m).has_value());
      // The same from another run's actor 0 (a run sharing the domain) is
      // that run's, not an impersonation.
      m.run_id = "another-run";
      ASSERT_TRUE(rogue->Publish(m).has_value());
    }
  });
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
  EXPECT_EQ(accounting_->rejected[BatchRejection::kFutureVersion], 1u);
  EXPECT_EQ(accounting_->rejected[BatchRejection::kImpersonation], 1u);
  EXPECT_EQ(accounting_->rejected[BatchRejection::kUnknownRun], 2u);
  EXPECT_EQ(accounting_->late, 0u);
}

TEST_F(Roles, TheLearnerWaitsForTheConfiguratorAndSamplesUnderWhatItApplied) {
  AddActor(0);
  config::ConfiguratorConfig rules;
  rules.add_max_change(0.5);
  const auto stats = Collect(
      0, {10.0},
      [&](int round) {
        // No configurator for 100 rounds (10 s): the learner waits, no batch is
        // simulated.
        if (round < 100) {
          EXPECT_EQ(actors_[0]->Report().transitions, 0u);
        } else if (round == 100) {
          StartConfigurator(rules);
        }
      },
      100ms);
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  ASSERT_TRUE(stats->applied_omega.has_value());
  EXPECT_DOUBLE_EQ((*stats->applied_omega)[0], 8.5);  // clipped: +0.5 at most
  ExpectSameSamples(out_, Reference(config_, theta_, {8.5}, 0));
}

TEST_F(Roles, ARejectedConfigurationFailsTheIterationWithTheReason) {
  StartConfigurator();
  AddActor(0);
  const auto stats = Collect(0, {8.0, 1.0});  // the space has one dimension
  ASSERT_FALSE(stats.has_value());
  EXPECT_EQ(stats.error().code(), ErrorCode::kFailedPrecondition);
  EXPECT_NE(stats.error().message().find("rejected"), std::string::npos);
  EXPECT_NE(stats.error().message().find("2 values"), std::string::npos)
      << stats.error().message();
}

TEST_F(Roles, ManualApprovalHoldsTheRunUntilTheOperatorsVerdict) {
  config::ConfiguratorConfig rules;
  rules.set_manual_approval(true);
  StartConfigurator(rules);
  AddActor(0);
  const ApprovalBox operator_box(dir_);
  bool approved = false;
  const auto stats = Collect(0, {8.0}, [&](int round) {
    if (round < 20) {
      ASSERT_TRUE(configurator_->awaiting_approval().has_value());
      EXPECT_EQ(operator_box.Pending(), 0u);
      EXPECT_EQ(actors_[0]->Report().transitions, 0u);
    } else if (!approved) {
      ASSERT_TRUE(operator_box.Give(0, {.approved = true}).has_value());
      approved = true;
    }
  });
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  EXPECT_FALSE(configurator_->awaiting_approval().has_value());
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
}

TEST_F(Roles, ARestartedConfiguratorReloadsTheConfigurationInForce) {
  config::ConfiguratorConfig rules;
  rules.add_max_change(1.0);
  StartConfigurator(rules);
  AddActor(0);
  ASSERT_TRUE(Collect(0, {9.0}).has_value());
  StopConfigurator();
  StartConfigurator(rules);  // reads configurations.csv
  EXPECT_EQ(configurator_->current(), std::vector<double>{9.0});
  // The rate limit applies from the reloaded ω, not from ω_0 = 8.
  const auto stats = Collect(1, {11.0});
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  EXPECT_DOUBLE_EQ((*stats->applied_omega)[0], 10.0);
}

TEST_F(Roles, NoBatchForTheProgressTimeoutEndsTheIteration) {
  StartConfigurator();
  const auto stats = Collect(
      0, {8.0}, [](int) {}, 1s);
  ASSERT_FALSE(stats.has_value());
  EXPECT_EQ(stats.error().code(), ErrorCode::kDeadlineExceeded);
  EXPECT_NE(
      stats.error().message().find("no batches and no steps for 60000 ms"),
      std::string::npos)
      << stats.error().message();
}

// An environment that fails at its third step wherever it runs (as a Python
// environment with a bug does), registered the way every environment is.
class BrokenWalk final : public ConfMdp {
 public:
  BrokenWalk()
      : spec_{.name = "broken-walk",
              .observation_space = Space::Box({-1e9}, {1e9}),
              .action_space = Space::Discrete(2),
              .configuration_space = {.names = {"w"},
                                      .low = {0.0},
                                      .high = {1.0},
                                      .default_value = {0.5}},
              .max_episode_steps = 10} {}
  const EnvSpec& spec() const override { return spec_; }
  Status Configure(std::span<const double> omega) override {
    REMPS_RETURN_IF_ERROR(spec_.configuration_space.Validate(omega));
    omega_ = omega[0];
    return OkStatus();
  }
  std::span<const double> configuration() const override {
    return {&omega_, 1};
  }
  void Reset(Rng&, std::span<double> observation) override {
    steps_ = 0;
    running_ = true;
    observation[0] = 0;
  }
  StepOutcome Step(std::span<const double>, Rng&,
                   std::span<double> observation) override {
    observation[0] = ++steps_;
    if (steps_ < 3) return {.reward = 1};
    running_ = false;
    return {.kind = StepKind::kTerminal};
  }
  bool episode_running() const override { return running_; }
  std::unique_ptr<ConfMdp> Clone() const override {
    return std::make_unique<BrokenWalk>(*this);
  }
  Status status() const override {
    return steps_ >= 3 ? FailedPreconditionError("the walk broke at step 3")
                       : OkStatus();
  }

 private:
  EnvSpec spec_;
  double omega_ = 0.5;
  int steps_ = 0;
  bool running_ = false;
};

REMPS_REGISTER_ENVIRONMENT((EnvironmentRegistration{
    .name = "broken-walk",
    .summary = "fails at its third step (roles_test)",
    .make =
        [](const EnvironmentArguments&) -> Result<std::unique_ptr<ConfMdp>> {
      return std::make_unique<BrokenWalk>();
    }}));

class RolesWithABrokenEnvironment : public Roles {
 protected:
  config::ExperimentConfig Config() override {
    auto config = ParseExperimentConfig(
        R"pb(
          name: "broken"
          environment { registered { name: "broken-walk" } }
          policy { linear_softmax {} }
          algorithm { reps {} }
        )pb",
        "test");
    EXPECT_TRUE(config.has_value()) << config.error().message();
    return *config;
  }
};

TEST_F(RolesWithABrokenEnvironment, TheRunStopsWhenEveryActorFailsItsWork) {
  StartConfigurator();
  AddActor(0);
  AddActor(1);
  // Well within the 60 s without batches after which the iteration would
  // end anyway (10 ms a round).
  const auto start = clock_.Now();
  const auto stats = Collect(0, {0.5});
  ASSERT_FALSE(stats.has_value());
  EXPECT_EQ(stats.error().code(), ErrorCode::kFailedPrecondition);
  EXPECT_NE(stats.error().message().find(
                "every actor failed its work in iteration 0; actor 0: "),
            std::string::npos)
      << stats.error().message();
  EXPECT_NE(stats.error().message().find("the walk broke at step 3"),
            std::string::npos);
  EXPECT_LT(clock_.Now() - start, 10s);
}

// A sampler that waits for two actors before its first iteration.
class RolesAwaitingTwoActors : public Roles {
 protected:
  DistributedSamplerOptions SamplerOptions() override {
    return {.run_id = kRun, .min_actors = 2, .accounting = accounting_};
  }
};

TEST_F(RolesAwaitingTwoActors, TheFirstIterationWaitsForTheActorsItWasToldOf) {
  StartConfigurator();
  AddActor(0);
  const auto stats = Collect(0, {8.0}, [&](int round) {
    if (round < 30) {
      EXPECT_EQ(actors_[0]->Report().transitions, 0u);
    } else if (round == 30) {
      AddActor(1);
    }
  });
  ASSERT_TRUE(stats.has_value()) << stats.error().message();
  EXPECT_EQ(stats->transport->live_actors, 2u);
  ExpectSameSamples(out_, Reference(config_, theta_, {8.0}, 0));
}

TEST_F(RolesAwaitingTwoActors, NoActorAtAllEndsTheRunAfterTheProgressTimeout) {
  StartConfigurator();
  const auto stats = Collect(
      0, {8.0}, [](int) {}, 1s);
  ASSERT_FALSE(stats.has_value());
  EXPECT_EQ(stats.error().code(), ErrorCode::kDeadlineExceeded);
  EXPECT_NE(stats.error().message().find("no actor joined"), std::string::npos)
      << stats.error().message();
}

TEST_F(Roles, RolesStopWhenTheLearnerAnnouncesTheEndOfTheRun) {
  StartConfigurator();
  AddActor(0);
  ASSERT_TRUE(Collect(0).has_value());
  EXPECT_EQ(actors_[0]->StopReason(), std::nullopt);
  EXPECT_EQ(configurator_->StopReason(), std::nullopt);
  auto reports = *learner_bus_->PublishReports();
  ASSERT_TRUE(reports
                  ->Publish({.run_id = kRun,
                             .role = ProcessReport::Role::kLearner,
                             .run_ended = true,
                             .message = "done"})
                  .has_value());
  // Actors hear it on the parameters topic (not on the report topic, which
  // would bring them every other actor's heartbeat).
  Round();
  EXPECT_EQ(actors_[0]->StopReason(), std::nullopt);
  auto parameters = *learner_bus_->PublishParameters();
  ASSERT_TRUE(
      parameters->Publish({.run_id = kRun, .run_ended = true}).has_value());
  Round();
  EXPECT_EQ(actors_[0]->StopReason(), "the run ended");
  EXPECT_EQ(configurator_->StopReason(), "the run ended (learner: done)");
}

TEST_F(Roles, AnActorThatNeverHearsItsLearnerStops) {
  const size_t lonely = AddActor(5);
  clock_.Advance(kDefaultLearnerSilenceLimit + 1s);
  Round();
  ASSERT_TRUE(actors_[lonely]->StopReason().has_value());
  EXPECT_NE(actors_[lonely]->StopReason()->find("no learner of run"),
            std::string::npos);
}

TEST_F(Roles, AConfiguratorStopsWhenItsLearnerFallsSilent) {
  StartConfigurator();
  AddActor(0);
  ASSERT_TRUE(Collect(0).has_value());
  clock_.Advance(kDefaultLearnerSilenceLimit - 1s);
  Round();
  EXPECT_EQ(actors_[0]->StopReason(), std::nullopt);
  clock_.Advance(2s);
  Round();
  // The configurator hears the learner's reports (every second while it
  // waits), so a silence means the learner is gone. Actors do not read
  // reports: once they heard their learner, only its announcement ends them.
  ASSERT_TRUE(configurator_->StopReason().has_value());
  EXPECT_NE(configurator_->StopReason()->find("has been silent for"),
            std::string::npos);
  EXPECT_EQ(actors_[0]->StopReason(), std::nullopt);
}

}  // namespace
}  // namespace remps

namespace remps {
namespace {

// An actor with several rollout workers, run as remps-actor runs it: its own
// threads, the steady clock. Its assignments run side by side and the learner
// still gets the in-process sample set, iteration after iteration.
TEST(ActorWorkersTest, OneActorWithFourWorkersCollectsTheInProcessSampleSet) {
  const config::ExperimentConfig config = CartPoleConfig();
  auto env = *MakeEnvironment(config.environment());
  InProcessNetwork network;
  auto learner_bus = network.Connect();
  auto sampler = *DistributedSampler::Create(
      *learner_bus, {.run_id = kRun, .min_actors = 1}, env->spec());

  auto configurator_bus = network.Connect();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("remps_actor_workers_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto configurator = *ConfiguratorRole::Create(
      *configurator_bus,
      *MakeConfigurationPolicy({}, env->spec().configuration_space),
      *ConfigurationHistory::Open(dir / "configurations.csv"), ApprovalBox(dir),
      {.run_id = kRun, .initial_omega = {8.0}});

  auto actor_bus = network.Connect();
  auto actor = ActorRole::Create(
      *actor_bus, *ActorCore::Create(config, kRun, 0),
      {.run_id = kRun, .actor_id = 0, .workers = 4, .make_core = [&] {
         return ActorCore::Create(config, kRun, 0);
       }});
  ASSERT_TRUE(actor) << actor.error().message();

  std::atomic<bool> stop = false;
  std::jthread configurator_thread(
      [&] { (void)configurator->Run([&] { return stop.load(); }); });
  std::jthread actor_thread(
      [&] { (void)(*actor)->Run([&] { return stop.load(); }); });

  const std::vector<double> theta(
      (*MakePolicy(config.policy(), env->spec(), 1))->num_params(), 0.0);
  const std::vector<double> omega = {8.0};
  for (uint64_t k = 0; k < 2; ++k) {
    TransitionBatch out(env->spec().observation_space.dim(),
                        env->spec().action_space.dim(), kBudget);
    const auto stats = sampler->Collect(theta, omega, k, out);
    ASSERT_TRUE(stats.has_value()) << stats.error().message();
    ExpectSameSamples(out, Reference(config, theta, {8.0}, k));
  }
  EXPECT_EQ((*actor)->Report().workers, 4u);
  stop = true;
  actor_thread.join();
  configurator_thread.join();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace remps
