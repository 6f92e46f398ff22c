#include "common/transport/in_process_bus.h"

#include <gtest/gtest.h>

namespace remps {
namespace {

using namespace std::chrono_literals;

TEST(InProcessBusTest, EverySubscriberGetsEachMessageWithItsSender) {
  InProcessNetwork network;
  auto learner = network.Connect();
  auto actor_a = network.Connect();
  auto actor_b = network.Connect();
  auto publisher = learner->PublishAssignments().value();
  auto a = actor_a->SubscribeAssignments().value();
  auto b = actor_b->SubscribeAssignments().value();
  ASSERT_TRUE(publisher->Publish({.run_id = "r", .actor_id = 3}).has_value());
  for (Subscriber<AssignmentMessage>* s : {a.get(), b.get()}) {
    const auto delivery = s->Take();
    ASSERT_TRUE(delivery.has_value());
    ASSERT_TRUE(delivery->message.has_value());
    EXPECT_EQ(delivery->message->actor_id, 3u);
    EXPECT_EQ(delivery->sender, learner->id());
    EXPECT_FALSE(s->Take().has_value());
  }
  EXPECT_NE(actor_a->id(), actor_b->id());
}

TEST(InProcessBusTest, LatestTopicsGiveLateSubscribersTheLastMessageOnly) {
  InProcessNetwork network;
  auto learner = network.Connect();
  auto publisher = learner->PublishParameters().value();
  ASSERT_TRUE(publisher->Publish({.run_id = "r", .version = 1}).has_value());
  ASSERT_TRUE(publisher->Publish({.run_id = "r", .version = 2}).has_value());
  auto late = network.Connect();
  auto subscriber = late->SubscribeParameters().value();
  const auto delivery = subscriber->Take();
  ASSERT_TRUE(delivery.has_value());
  EXPECT_EQ(delivery->message->version, 2u);
  EXPECT_FALSE(subscriber->Take().has_value());
}

TEST(InProcessBusTest, StreamTopicsGiveLateSubscribersNothingOld) {
  InProcessNetwork network;
  auto actor = network.Connect();
  auto publisher = actor->PublishReports().value();
  ASSERT_TRUE(publisher->Publish({.run_id = "old"}).has_value());
  auto monitor = network.Connect();
  auto subscriber = monitor->SubscribeReports().value();
  EXPECT_FALSE(subscriber->Take().has_value());
  EXPECT_FALSE(subscriber->WaitForData(1ms));
  ASSERT_TRUE(publisher->Publish({.run_id = "new"}).has_value());
  EXPECT_TRUE(subscriber->WaitForData(1ms));
  EXPECT_EQ(subscriber->Take()->message->run_id, "new");
}

TEST(InProcessBusTest, PublishersTellWhichParticipantsTheyReach) {
  InProcessNetwork network;
  auto learner = network.Connect();
  auto actor = network.Connect();
  auto publisher = learner->PublishAssignments().value();
  EXPECT_FALSE(publisher->Reaches(actor->id()));
  {
    auto subscriber = actor->SubscribeAssignments().value();
    EXPECT_TRUE(publisher->Reaches(actor->id()));
  }
  EXPECT_FALSE(publisher->Reaches(actor->id()));  // the subscriber is gone
}

}  // namespace
}  // namespace remps
