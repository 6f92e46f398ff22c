// Two participants in this process exchange samples over the shared-memory-only
// profile (intraprocess delivery is off in the profile, so the real transport
// and serialisation are used). A domain id derived from the process id keeps
// concurrent test processes apart; every wait is bounded.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>

#include "common/base/status_matchers.h"
#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_bus.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "remps_topicsPubSubTypes.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

// This test process's domain (test_domain.h).
uint32_t TestDomain() {
  static const int domain = ReserveTestDomain();
  return static_cast<uint32_t>(domain);
}

// Polls `done` until it holds or `timeout` passes; the bound keeps a broken
// transport from hanging the suite.
template <typename Predicate>
bool WaitUntil(Predicate done, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

TEST(DdsLoopbackTest, BatchesArriveInOrderAndIntact) {
  auto a =
      DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES, "remps_shm");
  auto b =
      DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES, "remps_shm");
  ASSERT_TRUE(a.has_value()) << a.error().message();
  ASSERT_TRUE(b.has_value()) << b.error().message();
  auto writer = (*a)->CreateWriter<wire::TransitionBatchPubSubType>(
      "test_batches", "remps_stream");
  auto reader = (*b)->CreateReader<wire::TransitionBatchPubSubType>(
      "test_batches", "remps_stream");
  ASSERT_TRUE(writer.has_value()) << writer.error().message();
  ASSERT_TRUE(reader.has_value()) << reader.error().message();
  ASSERT_TRUE(
      WaitUntil([&] { return (*writer)->matched_readers() == 1; }, 10s));

  const int kBatches = 3;
  for (int k = 0; k < kBatches; ++k) {
    BatchMessage m{.run_id = "loop",
                   .actor_id = 1,
                   .sequence_number = uint64_t(k),
                   .batch = TransitionBatch(4, 1, 1000)};
    const std::vector<double> s{0.1 * k, 0, 0, 0}, action{double(k % 2)};
    while (!m.batch.full())
      m.batch.Append(s, action, s, k, DoneFlag::kRunning, k, -0.7);
    wire::TransitionBatch sample;
    ToWire(m, sample);
    ASSERT_TRUE((*writer)->Write(sample).has_value());
  }
  std::vector<BatchMessage> received;
  ASSERT_TRUE(WaitUntil(
      [&] {
        wire::TransitionBatch sample;
        while ((*reader)->Take(sample)) {
          auto m = FromWire(sample);
          EXPECT_TRUE(m.has_value());
          if (m) received.push_back(std::move(*m));
        }
        return received.size() == kBatches;
      },
      10s));
  for (int k = 0; k < kBatches; ++k) {
    EXPECT_EQ(received[k].sequence_number, uint64_t(k));
    ASSERT_EQ(received[k].batch.size(), 1000u);
    EXPECT_FLOAT_EQ(received[k].batch.state(999)[0], 0.1f * k);
    EXPECT_EQ(received[k].batch.reward(0), float(k));
  }
  reader->reset();
  writer->reset();
}

// `episodes` cart-pole-shaped episodes of 50 transitions (s' the next s
// within an episode), sequence number `sequence`.
BatchMessage Episodes(uint64_t sequence, size_t episodes) {
  BatchMessage m{.run_id = "loop",
                 .actor_id = 2,
                 .policy_version = 4,
                 .configuration_version = 4,
                 .sequence_number = sequence,
                 .batch = TransitionBatch(4, 1, episodes * 50)};
  for (size_t e = 0; e < episodes; ++e) {
    for (int t = 0; t < 50; ++t) {
      const std::vector<double> s{0.1 * t, double(e), double(sequence), 0},
          next{0.1 * (t + 1), double(e), double(sequence), 0};
      m.batch.Append(s, std::vector<double>{double(t % 2)}, next, 1,
                     t == 49 ? DoneFlag::kTerminal : DoneFlag::kRunning, e,
                     -0.69);
    }
  }
  return m;
}

// On one machine without security the actors' batches travel as blocks by
// data-sharing; the learner's subscriber reads them, a batch of several
// blocks included, and the sequence wire beside them.
TEST(DdsLoopbackTest, BatchesArriveOverTheBusOnBothWires) {
  const DdsBusOptions options{.domain_id = TestDomain(),
                              .profiles = REMPS_DDS_PROFILES};
  ASSERT_TRUE(UsesBlockWire(options));
  EXPECT_FALSE(UsesBlockWire({.participant_profile = "remps_udp"}));
  EXPECT_FALSE(UsesBlockWire({.security_dir = "/some/dir"}));
  const std::set<std::string> before = SegmentsNow();
  auto actor = ConnectDdsBus(options);
  auto learner = ConnectDdsBus(options);
  ASSERT_TRUE(actor.has_value()) << actor.error().message();
  ASSERT_TRUE(learner.has_value()) << learner.error().message();
  auto batches = (*learner)->SubscribeBatches();
  auto blocks = (*actor)->PublishBatches();
  ASSERT_TRUE(batches.has_value()) << batches.error().message();
  ASSERT_TRUE(blocks.has_value()) << blocks.error().message();
  // Data-sharing is in force: the block writer's pool is a file of its own,
  // named by the writer's GUID, whose entity kind 3 is a writer of an
  // unkeyed topic (a data-sharing reader has a file too, kind 4).
  const std::set<std::string> after = SegmentsNow();
  EXPECT_TRUE(std::any_of(after.begin(), after.end(), [&](const auto& name) {
    return name.rfind("fast_datasharing_", 0) == 0 && name.ends_with(".3") &&
           !before.count(name);
  }));
  auto other = DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES,
                                      topics::kParticipantProfile);
  ASSERT_TRUE(other.has_value());
  auto sequences = (*other)->CreateWriter<wire::TransitionBatchPubSubType>(
      topics::kTransitions, topics::kStreamProfile);
  ASSERT_TRUE(sequences.has_value());
  ASSERT_TRUE(WaitUntil(
      [&] {
        return (*actor)->id() != ParticipantId{} &&
               (*blocks)->Reaches((*learner)->id()) &&
               (*sequences)->matched_readers() == 1;
      },
      10s));

  // 2 episodes; 400 episodes (20 000 transitions: three blocks); 3 episodes.
  const std::vector<BatchMessage> sent = {Episodes(0, 2), Episodes(1, 400),
                                          Episodes(2, 3)};
  for (const BatchMessage& m : sent) ASSERT_TRUE((*blocks)->Publish(m));
  wire::TransitionBatch on_wire;
  BatchMessage from_other = Episodes(7, 1);
  from_other.actor_id = 9;
  ToWire(from_other, on_wire);
  ASSERT_TRUE((*sequences)->Write(on_wire));

  std::vector<BatchMessage> received;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (received.size() < sent.size() + 1 &&
         std::chrono::steady_clock::now() < deadline) {
    (*batches)->WaitForData(100ms);
    while (auto delivery = (*batches)->Take()) {
      ASSERT_TRUE(delivery->message.has_value())
          << delivery->message.error().message();
      received.push_back(std::move(*delivery->message));
    }
  }
  ASSERT_EQ(received.size(), sent.size() + 1);
  std::sort(received.begin(), received.end(), [](const auto& x, const auto& y) {
    return x.sequence_number < y.sequence_number;
  });
  for (size_t k = 0; k <= sent.size(); ++k) {
    const BatchMessage& expected = k < sent.size() ? sent[k] : from_other;
    const BatchMessage& got = received[k];
    EXPECT_EQ(got.actor_id, expected.actor_id);
    EXPECT_EQ(got.sequence_number, expected.sequence_number);
    ASSERT_EQ(got.batch.size(), expected.batch.size());
    const TransitionColumns x = got.batch.columns(),
                            y = expected.batch.columns();
    EXPECT_TRUE(std::equal(x.states.begin(), x.states.end(), y.states.begin()));
    EXPECT_TRUE(std::equal(x.next_states.begin(), x.next_states.end(),
                           y.next_states.begin()));
    EXPECT_TRUE(std::equal(x.done.begin(), x.done.end(), y.done.begin()));
    EXPECT_TRUE(std::equal(x.episode_ids.begin(), x.episode_ids.end(),
                           y.episode_ids.begin()));
  }
  // A spent batch's memory carries the next one.
  (*batches)->Recycle(std::move(received[0]));
  ASSERT_TRUE((*blocks)->Publish(Episodes(3, 2)));
  std::optional<Delivery<BatchMessage>> again;
  ASSERT_TRUE(WaitUntil(
      [&] {
        (*batches)->WaitForData(10ms);
        again = (*batches)->Take();
        return again.has_value();
      },
      10s));
  ASSERT_TRUE(again->message.has_value());
  EXPECT_EQ(again->message->sequence_number, 3u);
  sequences->reset();
}

TEST(DdsLoopbackTest, ALateReaderGetsOnlyTheLatestParameters) {
  auto a =
      DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES, "remps_shm");
  ASSERT_TRUE(a.has_value()) << a.error().message();
  auto writer = (*a)->CreateWriter<wire::ParameterUpdatePubSubType>(
      "test_params", "remps_latest");
  ASSERT_TRUE(writer.has_value());
  for (uint64_t version = 1; version <= 3; ++version) {
    wire::ParameterUpdate update;
    ToWire(
        ParameterMessage{
            .run_id = "loop", .version = version, .theta = {double(version)}},
        update);
    ASSERT_TRUE((*writer)->Write(update).has_value());
  }
  auto b =
      DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES, "remps_shm");
  ASSERT_TRUE(b.has_value());
  auto reader = (*b)->CreateReader<wire::ParameterUpdatePubSubType>(
      "test_params", "remps_latest");
  ASSERT_TRUE(reader.has_value());
  std::vector<uint64_t> versions;
  ASSERT_TRUE(WaitUntil(
      [&] {
        wire::ParameterUpdate update;
        while ((*reader)->Take(update)) versions.push_back(update.version());
        return !versions.empty();
      },
      10s));
  EXPECT_EQ(versions, std::vector<uint64_t>{3});
  reader->reset();
  writer->reset();
}

// Each actor's process receives the assignments addressed to it and the
// learner's keepalives, nothing of another actor's.
TEST(DdsLoopbackTest, AnAssignmentReachesItsActorOnly) {
  const DdsBusOptions options{.domain_id = TestDomain(),
                              .profiles = REMPS_DDS_PROFILES};
  auto learner = ConnectDdsBus(options);
  auto first = ConnectDdsBus(options);
  auto second = ConnectDdsBus(options);
  auto watcher = ConnectDdsBus(options);  // a tool reading every assignment
  ASSERT_TRUE(learner && first && second && watcher);
  auto assignments = (*learner)->PublishAssignments();
  auto to_first = (*first)->SubscribeAssignmentsTo(1);
  auto to_second = (*second)->SubscribeAssignmentsTo(2);
  auto all = (*watcher)->SubscribeAssignments();
  ASSERT_TRUE(assignments && to_first && to_second && all);
  // One reader per participant, so that reaching each is reaching its reader.
  ASSERT_TRUE(WaitUntil(
      [&] {
        return (*assignments)->Reaches((*first)->id()) &&
               (*assignments)->Reaches((*second)->id()) &&
               (*assignments)->Reaches((*watcher)->id());
      },
      10s));
  const std::vector<uint32_t> addressees = {1, 2, 1, kUnassignedActorId, 3, 2};
  for (size_t k = 0; k < addressees.size(); ++k) {
    // A keepalive, as the learner sends it, carries no episodes.
    const bool keepalive = addressees[k] == kUnassignedActorId;
    ASSERT_TRUE(
        (*assignments)
            ->Publish({.run_id = "r",
                       .actor_id = addressees[k],
                       .sequence_number = k,
                       .episode_ids = keepalive ? std::vector<uint64_t>{}
                                                : std::vector<uint64_t>{k}})
            .has_value());
  }
  // Sequence numbers received by `subscriber` until it has `count`.
  auto receive = [](Subscriber<AssignmentMessage>& subscriber, size_t count) {
    std::vector<uint64_t> sequences;
    WaitUntil(
        [&] {
          while (auto delivery = subscriber.Take()) {
            if (delivery->message)
              sequences.push_back(delivery->message->sequence_number);
            else
              ADD_FAILURE() << delivery->message.error().message();
          }
          return sequences.size() >= count;
        },
        10s);
    return sequences;
  };
  // The plain reader had all six: everything was delivered by then.
  EXPECT_EQ(receive(**all, 6), (std::vector<uint64_t>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(receive(**to_first, 3), (std::vector<uint64_t>{0, 2, 3}));
  EXPECT_EQ(receive(**to_second, 3), (std::vector<uint64_t>{1, 3, 5}));
  EXPECT_FALSE((*to_first)->Take().has_value());
  EXPECT_FALSE((*to_second)->Take().has_value());
}

// The learner assigns work to an actor only once its assignment writer
// reaches the actor's participant: a volatile topic drops what was written
// before.
TEST(DdsLoopbackTest, AWriterKnowsWhichParticipantsItReaches) {
  auto a =
      DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES, "remps_shm");
  auto b =
      DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES, "remps_shm");
  ASSERT_TRUE(a.has_value() && b.has_value());
  auto commands = (*a)->CreateWriter<wire::ProcessReportPubSubType>(
      "test_commands", "remps_commands");
  auto hello_writer = (*b)->CreateWriter<wire::ProcessReportPubSubType>(
      "test_hello", "remps_commands");
  auto hello_reader = (*a)->CreateReader<wire::ProcessReportPubSubType>(
      "test_hello", "remps_commands");
  ASSERT_TRUE(commands && hello_writer && hello_reader);
  // b's identity, as the learner learns an actor's: from its status writer.
  ASSERT_TRUE(
      WaitUntil([&] { return (*hello_writer)->matched_readers() == 1; }, 10s));
  ASSERT_TRUE((*hello_writer)->Write(wire::ProcessReport()).has_value());
  std::array<uint8_t, 16> guid{};
  ASSERT_TRUE(WaitUntil(
      [&] {
        wire::ProcessReport sample;
        return (*hello_reader)->Take(sample, &guid);
      },
      10s));
  ReaderMatches::ParticipantId participant;
  std::copy(guid.begin(), guid.begin() + participant.size(),
            participant.begin());
  EXPECT_FALSE((*commands)->Reaches(participant));  // b has no reader yet

  auto reader = (*b)->CreateReader<wire::ProcessReportPubSubType>(
      "test_commands", "remps_commands");
  ASSERT_TRUE(reader.has_value());
  EXPECT_TRUE(
      WaitUntil([&] { return (*commands)->Reaches(participant); }, 10s));
  reader->reset();
  EXPECT_TRUE(
      WaitUntil([&] { return !(*commands)->Reaches(participant); }, 10s));
  hello_reader->reset();
  hello_writer->reset();
  commands->reset();
}

// The /dev/shm ports this process has mapped.
std::set<std::string> OwnMappedPorts() {
  std::set<std::string> ports;
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    const size_t at = line.find("/dev/shm/fastrtps_port");
    if (at != std::string::npos) ports.insert(line.substr(at + 9));
  }
  return ports;
}

TEST(DdsParticipantTest, ANewParticipantTakesNoPortADeadOneLeft) {
  // What a participant killed with SIGKILL leaves: the lock files of its
  // unicast ports (id 0's discovery port, id 1's data port).
  const uint32_t first = 7410 + 250 * TestDomain();
  const std::vector<std::filesystem::path> left = {
      "/dev/shm/fastrtps_port" + std::to_string(first) + "_el",
      "/dev/shm/fastrtps_port" + std::to_string(first + 3) + "_el"};
  for (const auto& path : left) std::ofstream{path};
  auto a =
      DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES, "remps_shm");
  auto b =
      DdsParticipant::Create(TestDomain(), REMPS_DDS_PROFILES, "remps_shm");
  ASSERT_TRUE(a.has_value() && b.has_value());
  const std::set<std::string> mapped = OwnMappedPorts();
  for (const uint32_t port : {first, first + 1, first + 2, first + 3})
    EXPECT_FALSE(mapped.count("fastrtps_port" + std::to_string(port))) << port;
  for (const uint32_t port : {first + 4, first + 5, first + 6, first + 7})
    EXPECT_TRUE(mapped.count("fastrtps_port" + std::to_string(port))) << port;
  // And they still find each other.
  auto writer = (*a)->CreateWriter<wire::ProcessReportPubSubType>(
      "test_ids", "remps_commands");
  auto reader = (*b)->CreateReader<wire::ProcessReportPubSubType>(
      "test_ids", "remps_commands");
  ASSERT_TRUE(writer && reader);
  EXPECT_TRUE(
      WaitUntil([&] { return (*writer)->matched_readers() == 1; }, 10s));
  for (const auto& path : left) std::filesystem::remove(path);
}

TEST(DdsParticipantTest, BadProfileFileOrDomainIsAnError) {
  EXPECT_THAT(
      DdsParticipant::Create(5, "/nonexistent/profiles.xml", "remps_shm"),
      HasError(ErrorCode::kNotFound));
  EXPECT_THAT(DdsParticipant::Create(500, REMPS_DDS_PROFILES, "remps_shm"),
              HasError(ErrorCode::kOutOfRange));
}

}  // namespace
}  // namespace remps
