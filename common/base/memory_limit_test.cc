#include "common/base/memory_limit.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

namespace remps {
namespace {

namespace fs = std::filesystem;

class MemoryLimitTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::path(::testing::TempDir()) /
            ("memory_limit_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  void Write(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file) << text;
  }
  std::optional<MemoryBound> Limit() {
    return CgroupMemoryLimit(root_ / "cgroup", root_ / "sys", kPhysical);
  }

  static constexpr uint64_t kPhysical = uint64_t{24} << 30;
  fs::path root_;
};

TEST_F(MemoryLimitTest, TheTightestLimitOfAV2GroupAndItsAncestorsApplies) {
  Write(root_ / "cgroup", "0::/slurm/job_7/step_0\n");
  Write(root_ / "sys/slurm/memory.max", "max\n");
  Write(root_ / "sys/slurm/job_7/memory.max", "3221225472\n");  // 3 GiB
  Write(root_ / "sys/slurm/job_7/step_0/memory.max", "max\n");
  const auto limit = Limit();
  ASSERT_TRUE(limit.has_value());
  EXPECT_EQ(limit->bytes, uint64_t{3} << 30);
  EXPECT_NE(limit->source.find("job_7/memory.max"), std::string::npos)
      << limit->source;
}

TEST_F(MemoryLimitTest, AV1MemoryGroupIsReadToo) {
  Write(root_ / "cgroup", "5:cpu,cpuacct:/\n4:memory:/box\n0::/\n");
  Write(root_ / "sys/memory/box/memory.limit_in_bytes", "1073741824\n");
  Write(root_ / "sys/memory/memory.limit_in_bytes", "9223372036854771712\n");
  const auto limit = Limit();
  ASSERT_TRUE(limit.has_value());
  EXPECT_EQ(limit->bytes, uint64_t{1} << 30);
}

TEST_F(MemoryLimitTest, NoLimitBelowTheMachinesMemoryIsNoLimit) {
  Write(root_ / "cgroup", "0::/user.slice\n");
  Write(root_ / "sys/user.slice/memory.max", "max\n");
  EXPECT_FALSE(Limit().has_value());
  Write(root_ / "sys/user.slice/memory.max", "99999999999999\n");  // > 24 GiB
  EXPECT_FALSE(Limit().has_value());
  Write(root_ / "sys/user.slice/memory.max", "garbage\n");
  EXPECT_FALSE(Limit().has_value());
  fs::remove(root_ / "cgroup");  // no /proc/self/cgroup at all
  EXPECT_FALSE(Limit().has_value());
}

TEST(MemoryAvailableTest, IsPositiveAndSaysWhereItComesFrom) {
  const MemoryBound bound = MemoryAvailable();
  EXPECT_GT(bound.bytes, 0u);
  EXPECT_FALSE(bound.source.empty());
}

}  // namespace
}  // namespace remps
