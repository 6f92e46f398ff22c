#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "actor/actor_role.h"
#include "actor/actor_test_config.h"
#include "common/config/experiment_config.h"
#include "common/transport/in_process_bus.h"
#include "common/transport/rejoining_session.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

config::ExperimentConfig ChainConfig() { return ChainTestConfig("session"); }

// A subscriber whose messages never arrive: what a secured reader that lost
// its writer's key material sees.
template <typename M>
class DarkSubscriber final : public Subscriber<M> {
 public:
  explicit DarkSubscriber(std::unique_ptr<Subscriber<M>> inner)
      : inner_(std::move(inner)) {}
  bool WaitForData(std::chrono::milliseconds timeout) override {
    (void)inner_->WaitForData(timeout);
    return false;
  }
  std::optional<Delivery<M>> Take() override {
    while (inner_->Take()) {
    }
    return std::nullopt;
  }

 private:
  std::unique_ptr<Subscriber<M>> inner_;
};

// A participant of `network` whose parameters never arrive.
class BusWithDarkParameters final : public Bus {
 public:
  explicit BusWithDarkParameters(std::unique_ptr<Bus> inner)
      : inner_(std::move(inner)) {}
  ParticipantId id() const override { return inner_->id(); }
  PublisherOf<ParameterMessage> PublishParameters() override {
    return inner_->PublishParameters();
  }
  SubscriberOf<ParameterMessage> SubscribeParameters() override {
    REMPS_ASSIGN_OR_RETURN(auto inner, inner_->SubscribeParameters());
    return std::make_unique<DarkSubscriber<ParameterMessage>>(std::move(inner));
  }
  PublisherOf<ConfigurationMessage> PublishProposals() override {
    return inner_->PublishProposals();
  }
  SubscriberOf<ConfigurationMessage> SubscribeProposals() override {
    return inner_->SubscribeProposals();
  }
  PublisherOf<ConfigurationMessage> PublishConfigurations() override {
    return inner_->PublishConfigurations();
  }
  SubscriberOf<ConfigurationMessage> SubscribeConfigurations() override {
    return inner_->SubscribeConfigurations();
  }
  PublisherOf<AssignmentMessage> PublishAssignments() override {
    return inner_->PublishAssignments();
  }
  SubscriberOf<AssignmentMessage> SubscribeAssignments() override {
    return inner_->SubscribeAssignments();
  }
  SubscriberOf<AssignmentMessage> SubscribeAssignmentsTo(
      uint32_t actor) override {
    return inner_->SubscribeAssignmentsTo(actor);
  }
  PublisherOf<BatchMessage> PublishBatches() override {
    return inner_->PublishBatches();
  }
  SubscriberOf<BatchMessage> SubscribeBatches() override {
    return inner_->SubscribeBatches();
  }
  PublisherOf<ProcessReport> PublishReports() override {
    return inner_->PublishReports();
  }
  SubscriberOf<ProcessReport> SubscribeReports() override {
    return inner_->SubscribeReports();
  }

 private:
  std::unique_ptr<Bus> inner_;
};

// The learner's side, driven by the test: its parameters (kept for late
// subscribers), the applied configuration, keepalives, and the reports.
class FakeLearner {
 public:
  explicit FakeLearner(InProcessNetwork& network)
      : bus_(network.Connect()),
        assignments_(*bus_->PublishAssignments()),
        reports_(*bus_->SubscribeReports()),
        batches_(*bus_->SubscribeBatches()) {
    auto parameters = *bus_->PublishParameters();
    EXPECT_TRUE(
        parameters->Publish({.run_id = "run", .version = 1, .theta = {0.2}}));
    auto configurations = *bus_->PublishConfigurations();
    EXPECT_TRUE(configurations->Publish(
        {.run_id = "run",
         .version = 1,
         .omega = {0.8},
         .outcome = ConfigurationMessage::Outcome::kApplied}));
  }
  // Keeps the actors hearing it until a report of actor 3 holds parameters
  // version 1, for at most `bound` or until `stop`; the participant the
  // report came from.
  std::optional<ParticipantId> WaitForAnActorWithParameters(
      std::chrono::seconds bound,
      const std::atomic<bool>& stop = std::atomic<bool>(false)) {
    const auto deadline = std::chrono::steady_clock::now() + bound;
    for (int round = 0; !stop && std::chrono::steady_clock::now() < deadline;
         ++round) {
      (void)assignments_->Publish({.run_id = "run",
                                   .actor_id = kUnassignedActorId,
                                   .sequence_number = next_sequence_++});
      // Work now and then: what proves that parameters were published.
      if (round % 10 == 0) {
        (void)assignments_->Publish({.run_id = "run",
                                     .actor_id = 3,
                                     .iteration = 1,
                                     .policy_version = 1,
                                     .configuration_version = 1,
                                     .sequence_number = next_sequence_++,
                                     .episode_ids = {next_episode_++}});
      }
      (void)reports_->WaitForData(20ms);
      while (auto delivery = reports_->Take()) {
        if (delivery->message && delivery->message->process_id == 3 &&
            delivery->message->policy_version == 1)
          return delivery->sender;
      }
    }
    return std::nullopt;
  }

 private:
  std::unique_ptr<Bus> bus_;
  std::unique_ptr<Publisher<AssignmentMessage>> assignments_;
  std::unique_ptr<Subscriber<ProcessReport>> reports_;
  std::unique_ptr<Subscriber<BatchMessage>> batches_;  // matched, never read
  uint64_t next_sequence_ = 0;
  uint64_t next_episode_ = 0;
};

struct Session {
  InProcessNetwork network;
  config::ExperimentConfig config = ChainConfig();
  std::atomic<bool> stop{false};
  std::atomic<int> connects{0};
  std::vector<ParticipantId> participants;  // the session thread's

  RejoiningSessionOptions<ActorRole> Options(int dark_joins, int max_joins) {
    return {.connect = [this, dark_joins]() -> Result<std::unique_ptr<Bus>> {
              std::unique_ptr<Bus> bus = network.Connect();
              if (connects++ < dark_joins)
                bus = std::make_unique<BusWithDarkParameters>(std::move(bus));
              participants.push_back(bus->id());
              return bus;
            },
            .make_role = [this](Bus& bus, bool watch_join)
                -> Result<std::unique_ptr<ActorRole>> {
              REMPS_ASSIGN_OR_RETURN(auto core,
                                     ActorCore::Create(config, "run", 3));
              ActorRoleOptions options{
                  .run_id = "run", .actor_id = 3, .report_period = 20ms};
              if (watch_join) {
                options.join_health = JoinHealthOptions{
                    .window = 200ms, .keepalive_period = 200ms};
              }
              return ActorRole::Create(bus, std::move(core), options);
            },
            .stop = [this] { return stop.load(); },
            .max_joins = max_joins};
  }
};

TEST(ActorSessionTest, AJoinWithADarkStreamIsMadeAgainOnANewParticipant) {
  Session session;
  FakeLearner learner(session.network);
  std::optional<Result<RejoiningSessionOutcome>> outcome;
  std::thread actor(
      [&] { outcome = RunRejoiningSession<ActorRole>(session.Options(1, 5)); });
  const std::optional<ParticipantId> healed =
      learner.WaitForAnActorWithParameters(30s);
  session.stop = true;
  actor.join();
  ASSERT_TRUE(healed) << "the actor never held the learner's parameters";
  ASSERT_TRUE(outcome && outcome->has_value());
  EXPECT_EQ((*outcome)->joins, 2);
  ASSERT_EQ(session.participants.size(), 2u);
  EXPECT_EQ(*healed, session.participants[1]);
  EXPECT_NE(session.participants[0], session.participants[1]);
}

TEST(ActorSessionTest, TheLastJoinAllowedStaysUnwatched) {
  Session session;
  FakeLearner learner(session.network);
  std::optional<Result<RejoiningSessionOutcome>> outcome;
  std::atomic<bool> learner_stop{false};
  std::thread keepalives(
      [&] { (void)learner.WaitForAnActorWithParameters(30s, learner_stop); });
  std::thread actor([&] {
    outcome = RunRejoiningSession<ActorRole>(session.Options(100, 3));
  });
  // Every participant loses the parameters: the third one, not watched,
  // stays until it is stopped (the run's silence rules would end it).
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  while (session.connects < 3 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(5ms);  // a bounded poll of the count
  session.stop = true;
  actor.join();
  learner_stop = true;
  keepalives.join();
  ASSERT_TRUE(outcome && outcome->has_value());
  EXPECT_EQ((*outcome)->joins, 3);
  EXPECT_EQ(session.connects, 3);
}

TEST(ActorSessionTest, AHealthyJoinIsMadeOnce) {
  Session session;
  FakeLearner learner(session.network);
  RejoiningSessionOptions<ActorRole> options = session.Options(0, 1);
  std::optional<Result<RejoiningSessionOutcome>> outcome;
  std::thread actor([&] { outcome = RunRejoiningSession<ActorRole>(options); });
  const bool held = learner.WaitForAnActorWithParameters(30s).has_value();
  session.stop = true;
  actor.join();
  EXPECT_TRUE(held);
  ASSERT_TRUE(outcome && outcome->has_value());
  EXPECT_EQ((*outcome)->joins, 1);
  EXPECT_FALSE((*outcome)->stop_reason);
}

}  // namespace
}  // namespace remps
