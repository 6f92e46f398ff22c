// Every single-bit flip of a checkpoint, a transition recording and a fitted
// model is refused,
// naming the file: a damaged file is never used (seeded by the files' own
// content, bounded by their size).

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "common/model/gaussian_mlp_model.h"
#include "common/record/transition_record.h"
#include "learner/runner/checkpoint_io.h"

namespace remps {
namespace {

std::string ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

class FileDamageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("remps_file_damage_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Flips each bit of `good` in turn into `path` and counts the flips that
  // `read` accepted.
  template <typename Read>
  size_t AcceptedFlips(const std::string& good,
                       const std::filesystem::path& path, const Read& read) {
    RecordProperty("flips", static_cast<int>(8 * good.size()));
    size_t accepted = 0;
    for (size_t byte = 0; byte < good.size(); ++byte) {
      for (int bit = 0; bit < 8; ++bit) {
        std::string damaged = good;
        damaged[byte] = static_cast<char>(damaged[byte] ^ (1 << bit));
        WriteBytes(path, damaged);
        const auto result = read(path);
        if (result.has_value()) {
          ++accepted;
        } else {
          EXPECT_NE(result.error().message().find(path.string()),
                    std::string::npos)
              << result.error().message();
        }
      }
    }
    return accepted;
  }

  std::filesystem::path dir_;
};

TEST_F(FileDamageTest, EveryBitFlipOfACheckpointIsRefused) {
  state::Checkpoint checkpoint;
  checkpoint.set_run_id("damage");
  checkpoint.mutable_config()->set_name("damage");
  checkpoint.set_completed_iterations(7);
  for (double t : {0.25, -1.5, 3.0}) checkpoint.add_theta(t);
  checkpoint.add_omega(0.8);
  checkpoint.set_last_dual_x(0.05);
  const auto path = dir_ / "checkpoint.pb";
  ASSERT_TRUE(WriteCheckpoint(path, checkpoint).has_value());
  const std::string good = ReadBytes(path);
  ASSERT_TRUE(ReadCheckpoint(path).has_value());
  EXPECT_EQ(AcceptedFlips(good, path, ReadCheckpoint), 0u)
      << "of " << 8 * good.size() << " flips";
  // Empty and truncated files are named as such.
  WriteBytes(path, "");
  EXPECT_NE(ReadCheckpoint(path).error().message().find("is empty"),
            std::string::npos);
  WriteBytes(path, good.substr(0, good.size() - 1));
  EXPECT_NE(ReadCheckpoint(path).error().message().find("is damaged"),
            std::string::npos);
}

// Reads every chunk of the recording at `path`.
Status ReadRecording(const std::filesystem::path& path) {
  const std::filesystem::path paths[] = {path};
  return ForEachRecordedChunk(
      paths, [](const auto&, const auto&) { return OkStatus(); });
}

TEST_F(FileDamageTest, EveryBitFlipOfATransitionRecordingIsRefused) {
  record::RecordHeader header;
  header.set_environment("damage");
  header.set_state_dim(2);
  header.set_action_dim(1);
  header.set_configuration_dim(1);
  const auto path = dir_ / "actor-0.rec";
  auto writer = TransitionRecordWriter::Create(path, header);
  ASSERT_TRUE(writer.has_value());
  for (int chunk = 0; chunk < 2; ++chunk) {
    TransitionBatch batch(2, 1, 3);
    for (int t = 0; t < 3; ++t) {
      const double s[] = {0.5 * t, -1.25}, a[] = {1.0 * chunk},
                   next[] = {0.5 * t + 0.5, -1.0};
      batch.Append(s, a, next, 0.75 * t,
                   t == 2 ? DoneFlag::kTerminal : DoneFlag::kRunning, chunk,
                   0.0);
    }
    const double omega[] = {4.0 + chunk};
    ASSERT_TRUE(writer->Append(omega, batch).has_value());
  }
  ASSERT_TRUE(writer->Close().has_value());
  const std::string good = ReadBytes(path);
  ASSERT_TRUE(ReadRecording(path).has_value());
  EXPECT_EQ(AcceptedFlips(good, path, ReadRecording), 0u)
      << "of " << 8 * good.size() << " flips";
}

TEST_F(FileDamageTest, EveryBitFlipOfAFittedModelIsRefused) {
  const auto model = *GaussianMlpModel::Create(
      {.state_dim = 2, .action_dim = 1, .configuration_dim = 1, .hidden = {3}});
  const auto path = dir_ / "model.pb";
  ASSERT_TRUE(model.Save(path).has_value());
  const std::string good = ReadBytes(path);
  ASSERT_TRUE(GaussianMlpModel::Load(path).has_value());
  EXPECT_EQ(AcceptedFlips(good, path, GaussianMlpModel::Load), 0u)
      << "of " << 8 * good.size() << " flips";
}

}  // namespace
}  // namespace remps
