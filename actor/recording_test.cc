#include "actor/recording.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "common/base/status_matchers.h"
#include "common/config/experiment_config.h"
#include "common/record/transition_record.h"

namespace remps {
namespace {

namespace fs = std::filesystem;

config::ExperimentConfig CartPoleConfig() {
  return *ParseExperimentConfig(R"(
    name: "record"
    environment { cartpole {} }
    policy { linear_softmax {} }
    algorithm { remps { projection: PROJECTION_STATE_KERNEL } }
  )",
                                "test");
}

class RecordingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("remps_recording_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RecordingTest, WholeEpisodesUnderConfigurationsInsideTheRange) {
  const auto summary =
      RecordTransitions(CartPoleConfig(), {.out = dir_ / "a.rec",
                                           .transitions = 500,
                                           .seed = 3,
                                           .omega_low = {2.0},
                                           .omega_high = {5.0}});
  ASSERT_TRUE(summary.has_value()) << summary.error().message();
  EXPECT_GE(summary->transitions, 500u);
  auto reader = TransitionRecordReader::Open(dir_ / "a.rec");
  ASSERT_TRUE(reader.has_value());
  EXPECT_EQ(reader->header().environment(), "cartpole");
  uint64_t transitions = 0, chunks = 0;
  RecordedChunk chunk;
  std::vector<double> omegas;
  while (*reader->Next(chunk)) {
    ++chunks;
    transitions += chunk.batch->size();
    ASSERT_EQ(chunk.omega.size(), 1u);
    EXPECT_GE(chunk.omega[0], 2.0);
    EXPECT_LE(chunk.omega[0], 5.0);
    omegas.push_back(chunk.omega[0]);
    // One episode per chunk, ending in a terminal or the time limit.
    const DoneFlag last = chunk.batch->done(chunk.batch->size() - 1);
    EXPECT_TRUE(last == DoneFlag::kTerminal || last == DoneFlag::kTimeLimit);
  }
  EXPECT_EQ(transitions, summary->transitions);
  EXPECT_EQ(chunks, summary->episodes);
  EXPECT_NE(omegas.front(), omegas.back());
  // Another actor id draws another stream.
  const auto other = RecordTransitions(CartPoleConfig(), {.out = dir_ / "b.rec",
                                                          .transitions = 500,
                                                          .seed = 3,
                                                          .actor_id = 1,
                                                          .omega_low = {2.0},
                                                          .omega_high = {5.0}});
  ASSERT_TRUE(other.has_value());
  auto other_reader = TransitionRecordReader::Open(dir_ / "b.rec");
  ASSERT_TRUE(other_reader.has_value());
  ASSERT_TRUE(*other_reader->Next(chunk));
  EXPECT_NE(chunk.omega[0], omegas.front());
}

TEST_F(RecordingTest, RangesOutsideTheConfigurationSpaceAreRejected) {
  std::vector<double> low, high;
  ASSERT_TRUE(ParseOmegaRange("0.5:15", low, high).has_value());
  EXPECT_EQ(low, std::vector<double>{0.5});
  EXPECT_EQ(high, std::vector<double>{15});
  EXPECT_THAT(ParseOmegaRange("0.5-15", low, high),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_THAT(ParseOmegaRange("a:1", low, high),
              HasError(ErrorCode::kInvalidArgument));
  const auto outside = RecordTransitions(
      CartPoleConfig(),
      {.out = dir_ / "c.rec", .omega_low = {1}, .omega_high = {99}});
  ASSERT_FALSE(outside.has_value());
  EXPECT_NE(outside.error().message().find("not inside"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "c.rec"));
  EXPECT_THAT(RecordTransitions(CartPoleConfig(),
                                {.out = dir_ / "d.rec", .transitions = 0}),
              HasError(ErrorCode::kInvalidArgument));
}

TEST_F(RecordingTest, ACancelledRecordingLeavesAFileNoReaderTakes) {
  int asked = 0;
  const auto stopped = RecordTransitions(
      CartPoleConfig(), {.out = dir_ / "stopped.rec",
                         .transitions = 100000,
                         .cancelled = [&] { return ++asked > 3; }});
  ASSERT_FALSE(stopped.has_value());
  EXPECT_EQ(stopped.error().code(), ErrorCode::kUnavailable);
  auto reader = TransitionRecordReader::Open(dir_ / "stopped.rec");
  ASSERT_TRUE(reader.has_value());
  RecordedChunk chunk;
  int chunks = 0;
  Result<bool> more = true;
  while (more.has_value() && *more) {
    more = reader->Next(chunk);
    if (more.has_value() && *more) ++chunks;
  }
  EXPECT_EQ(chunks, 3);
  ASSERT_FALSE(more.has_value());
  EXPECT_NE(more.error().message().find("footer is missing"),
            std::string::npos);
}

TEST_F(RecordingTest, AFullDiskLeavesNoPartialRecording) {
  const fs::path out = dir_ / "full.rec";
  // The disk fills up after a few episodes: the file-size limit of a child.
  const pid_t child = fork();
  if (child == 0) {
    signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG
    const rlimit limit{.rlim_cur = 20000, .rlim_max = 20000};
    setrlimit(RLIMIT_FSIZE, &limit);
    const auto recorded = RecordTransitions(
        CartPoleConfig(), {.out = out, .transitions = 100000});
    const bool said_so =
        !recorded.has_value() &&
        recorded.error().message().find("disk full?") != std::string::npos &&
        recorded.error().message().find("was removed") != std::string::npos;
    _exit(said_so ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "the recording did not fail naming the full disk";
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace remps
