#include "common/base/file_io.h"

#include <gtest/gtest.h>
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
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  std::filesystem::remove(path);
  const Status bad = WriteFileAtomically("/nonexistent/dir/file", "x");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message().find("/nonexistent/dir/file"),
            std::string::npos);
}

}  // namespace
}  // namespace remps
