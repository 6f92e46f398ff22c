#include "common/base/file_io.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace remps {
namespace {

TEST(FileIoTest, ReplacesTheFileWholeAndLeavesNoTemporary) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("remps_file_io_" + std::to_string(::getpid()));
  ASSERT_TRUE(WriteFileAtomically(path, "first"));
  ASSERT_TRUE(WriteFileAtomically(path, "second"));
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "second");
  for (const auto& entry :
       std::filesystem::directory_iterator(path.parent_path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_FALSE(name.starts_with(path.filename().string() + ".") &&
                 name.ends_with(".tmp"))
        << "left behind: " << name;
  }
  std::filesystem::remove(path);
  const Status bad = WriteFileAtomically("/nonexistent/dir/file", "x");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message().find("/nonexistent/dir/file"),
            std::string::npos);
}

// A write that fails part-way (the disk full: here the file-size limit of a
// child process) leaves the old file as it was and no temporary behind.
TEST(FileIoTest, AFailedWriteLeavesTheFileAndNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("remps_file_io_full_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "summary.txt";
  ASSERT_TRUE(WriteFileAtomically(path, "old"));
  const pid_t child = fork();
  if (child == 0) {
    signal(SIGXFSZ, SIG_IGN);  // a write past the limit fails with EFBIG
    const rlimit limit{.rlim_cur = 64, .rlim_max = 64};
    setrlimit(RLIMIT_FSIZE, &limit);
    const Status status = WriteFileAtomically(path, std::string(4096, 'x'));
    _exit(!status && status.error().message().find("disk full?") !=
                         std::string::npos
              ? 0
              : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << "the write did not fail as disk full";
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "old");
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"summary.txt"});
  std::filesystem::remove_all(dir);
}

TEST(FileIoTest, ReadsARegularFileWithinItsBoundAndRefusesTheRest) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("remps_file_io_read_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(WriteFileAtomically(dir / "config.txt", "name: \"x\""));
  EXPECT_EQ(*ReadRegularFile(dir / "config.txt", 1024, "config file"),
            "name: \"x\"");
  // Larger than its kind may be.
  ASSERT_TRUE(WriteFileAtomically(dir / "big.txt", std::string(4096, 'x')));
  const auto big = ReadRegularFile(dir / "big.txt", 1024, "config file");
  ASSERT_FALSE(big.has_value());
  EXPECT_EQ(big.error().code(), ErrorCode::kOutOfRange);
  EXPECT_NE(big.error().message().find("big.txt"), std::string::npos);
  // A device never ends; a link to one is the device.
  const auto zero = ReadRegularFile("/dev/zero", 1024, "track");
  ASSERT_FALSE(zero.has_value());
  EXPECT_EQ(zero.error().message(),
            "track '/dev/zero' is a device, not a file");
  std::filesystem::create_symlink("/dev/zero", dir / "checkpoint.pb");
  EXPECT_FALSE(ReadRegularFile(dir / "checkpoint.pb", 1024, "checkpoint"));
  EXPECT_FALSE(RequireRegularFile(dir, "recording"));
  const auto missing = ReadRegularFile(dir / "nope", 1024, "model");
  ASSERT_FALSE(missing.has_value());
  EXPECT_EQ(missing.error().code(), ErrorCode::kNotFound);
  std::filesystem::remove_all(dir);
}

// Two writers replacing one file at once (the learner and the configurator
// both write bus.txt) both succeed, and the file is one of theirs whole.
TEST(FileIoTest, ConcurrentWritersOfOneFileBothSucceed) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("remps_file_io_race_" + std::to_string(::getpid()));
  std::atomic<int> failures{0};
  const auto write = [&](const std::string& text) {
    for (int i = 0; i < 200; ++i)
      if (!WriteFileAtomically(path, text)) ++failures;
  };
  std::thread a(write, std::string(1000, 'a')),
      b(write, std::string(1000, 'b'));
  a.join();
  b.join();
  EXPECT_EQ(failures.load(), 0);
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_TRUE(text.str() == std::string(1000, 'a') ||
              text.str() == std::string(1000, 'b'));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace remps
