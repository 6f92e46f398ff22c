// Two participants in this process exchange samples over the shared-memory-only
// profile (intraprocess delivery is off in the profile, so the real transport
// and serialisation are used). A domain id derived from the process id keeps
// concurrent test processes apart; every wait is bounded.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <thread>

#include "common/transport/dds/conversions.h"

#include "common/base/status_matchers.h"
#include "common/transport/dds/dds_participant.h"
#include "remps_topicsPubSubTypes.h"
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

TEST(DdsParticipantTest, BadProfileFileOrDomainIsAnError) {
  EXPECT_THAT(DdsParticipant::Create(5, "/nonexistent/profiles.xml", "remps_shm"),
              HasError(ErrorCode::kNotFound));
  EXPECT_THAT(DdsParticipant::Create(500, REMPS_DDS_PROFILES, "remps_shm"),
              HasError(ErrorCode::kOutOfRange));
}

}  // namespace
}  // namespace remps
