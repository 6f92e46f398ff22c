#include "common/base/file_io.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <unistd.h>

#include <fstream>
#include <sstream>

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
  std::thread a(write, std::string(1000, 'a')), b(write, std::string(1000, 'b'));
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
