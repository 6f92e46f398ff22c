#include "common/record/transition_record.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

namespace fs = std::filesystem;

record::RecordHeader Header() {
  record::RecordHeader header;
  header.set_environment("test");
  header.set_state_dim(2);
  header.set_action_dim(1);
  header.set_configuration_dim(1);
  return header;
}

// n transitions of a 2-D state whose values encode (episode, step).
TransitionBatch Batch(size_t n, uint64_t episode) {
  TransitionBatch batch(2, 1, n);
  for (size_t t = 0; t < n; ++t) {
    const double s[] = {static_cast<double>(episode), static_cast<double>(t)};
    const double s_next[] = {static_cast<double>(episode), t + 1.0};
    const double a[] = {static_cast<double>(t % 2)};
    batch.Append(s, a, s_next, 0.5 * t,
                 t + 1 == n ? DoneFlag::kTerminal : DoneFlag::kRunning, episode,
                 0.0);
  }
  return batch;
}

class TransitionRecordTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("remps_record_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes chunks of 3, 5 and 1 transitions under ω = 1, 2, 3.
  fs::path WriteThreeChunks(const std::string& name) {
    const fs::path path = dir_ / name;
    auto writer = TransitionRecordWriter::Create(path, Header());
    EXPECT_TRUE(writer.has_value());
    const size_t sizes[] = {3, 5, 1};
    for (int k = 0; k < 3; ++k) {
      const double omega[] = {k + 1.0};
      EXPECT_TRUE(writer->Append(omega, Batch(sizes[k], k)).has_value());
    }
    EXPECT_TRUE(writer->Close().has_value());
    return path;
  }

  // Reads the whole file; the error message if it fails.
  std::string ReadAll(const fs::path& path, std::vector<RecordedChunk>* out) {
    auto reader = TransitionRecordReader::Open(path);
    if (!reader) return reader.error().message();
    while (true) {
      RecordedChunk chunk;
      const auto more = reader->Next(chunk);
      if (!more) return more.error().message();
      if (!*more) return "";
      if (out) out->push_back(std::move(chunk));
    }
  }

  fs::path dir_;
};

TEST_F(TransitionRecordTest, RoundTripKeepsEveryColumnAndConfiguration) {
  const fs::path path = WriteThreeChunks("round_trip.rec");
  std::vector<RecordedChunk> chunks;
  ASSERT_EQ(ReadAll(path, &chunks), "");
  ASSERT_EQ(chunks.size(), 3u);
  const size_t sizes[] = {3, 5, 1};
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(chunks[k].omega, std::vector<double>{k + 1.0});
    const TransitionBatch expected = Batch(sizes[k], k);
    const TransitionBatch& got = *chunks[k].batch;
    ASSERT_EQ(got.size(), expected.size());
    for (size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got.state(i)[0], expected.state(i)[0]);
      EXPECT_EQ(got.state(i)[1], expected.state(i)[1]);
      EXPECT_EQ(got.next_state(i)[1], expected.next_state(i)[1]);
      EXPECT_EQ(got.action(i)[0], expected.action(i)[0]);
      EXPECT_EQ(got.reward(i), expected.reward(i));
      EXPECT_EQ(got.done(i), expected.done(i));
      EXPECT_EQ(got.episode_id(i), expected.episode_id(i));
    }
  }
}

TEST_F(TransitionRecordTest, ATruncatedFileIsDetectedWhereverItIsCut) {
  const fs::path path = WriteThreeChunks("whole.rec");
  const auto size = fs::file_size(path);
  std::string bytes(size, '\0');
  std::ifstream(path, std::ios::binary).read(bytes.data(), size);
  // Every proper prefix fails: inside the magic, the header, a chunk, between
  // two chunks, inside the footer.
  for (size_t cut = 0; cut < size; ++cut) {
    const fs::path part = dir_ / "cut.rec";
    std::ofstream(part, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), cut);
    EXPECT_NE(ReadAll(part, nullptr), "") << "cut at byte " << cut;
  }
}

TEST_F(TransitionRecordTest, AWriterThatWasNotClosedLeavesAnIncompleteFile) {
  const fs::path path = dir_ / "unclosed.rec";
  {
    auto writer = TransitionRecordWriter::Create(path, Header());
    ASSERT_TRUE(writer.has_value());
    const double omega[] = {1.0};
    ASSERT_TRUE(writer->Append(omega, Batch(4, 0)).has_value());
  }
  EXPECT_NE(ReadAll(path, nullptr).find("footer is missing"),
            std::string::npos);
}

TEST_F(TransitionRecordTest, ForeignAndInconsistentInputIsRejected) {
  const fs::path foreign = dir_ / "foreign.rec";
  std::ofstream(foreign) << "iteration,samples\n0,100\n";
  EXPECT_NE(ReadAll(foreign, nullptr).find("not a remps transition recording"),
            std::string::npos);
  EXPECT_NE(ReadAll(dir_ / "missing.rec", nullptr).find("does not exist"),
            std::string::npos);
  EXPECT_NE(ReadAll("/dev/zero", nullptr).find("is a device, not a file"),
            std::string::npos);
  const fs::path old_format = dir_ / "old.rec";
  std::ofstream(old_format, std::ios::binary) << "REMPSREC\x0a\x02\x08\x01";
  EXPECT_NE(ReadAll(old_format, nullptr).find("format 1, without checksums"),
            std::string::npos);
  // A changed byte inside a chunk.
  const fs::path damaged = WriteThreeChunks("damaged.rec");
  {
    std::fstream file(damaged, std::ios::binary | std::ios::in | std::ios::out);
    file.seekp(static_cast<std::streamoff>(fs::file_size(damaged) / 2));
    file.put('\x7f');
  }
  EXPECT_NE(ReadAll(damaged, nullptr).find("checksum does not match"),
            std::string::npos);
  // Trailing bytes after the footer.
  const fs::path extended = WriteThreeChunks("extended.rec");
  std::ofstream(extended, std::ios::binary | std::ios::app) << "x";
  EXPECT_NE(ReadAll(extended, nullptr).find("after the footer"),
            std::string::npos);

  record::RecordHeader bad = Header();
  bad.set_state_dim(0);
  EXPECT_FALSE(TransitionRecordWriter::Create(dir_ / "bad.rec", bad));
  auto writer = TransitionRecordWriter::Create(dir_ / "dims.rec", Header());
  ASSERT_TRUE(writer.has_value());
  const double two_omegas[] = {1.0, 2.0};
  EXPECT_THAT(writer->Append(two_omegas, Batch(2, 0)),
              HasError(ErrorCode::kInvalidArgument));
  EXPECT_FALSE(
      writer->Append(std::vector<double>{1.0}, TransitionBatch(3, 1, 2)));
}

TEST_F(TransitionRecordTest, FilesOfDifferentShapeCannotBeReadTogether) {
  const fs::path a = WriteThreeChunks("a.rec");
  record::RecordHeader other = Header();
  other.set_state_dim(3);
  const fs::path b = dir_ / "b.rec";
  auto writer = TransitionRecordWriter::Create(b, other);
  ASSERT_TRUE(writer.has_value());
  ASSERT_TRUE(writer->Close().has_value());
  size_t chunks = 0;
  const std::vector<fs::path> same = {a, a};
  ASSERT_TRUE(ForEachRecordedChunk(same, [&](const auto&, const auto&) {
                ++chunks;
                return OkStatus();
              }).has_value());
  EXPECT_EQ(chunks, 6u);
  const std::vector<fs::path> mixed = {a, b};
  const Status status = ForEachRecordedChunk(
      mixed, [](const auto&, const auto&) { return OkStatus(); });
  ASSERT_FALSE(status.has_value());
  EXPECT_NE(status.error().message().find("b.rec"), std::string::npos);
}

}  // namespace
}  // namespace remps
