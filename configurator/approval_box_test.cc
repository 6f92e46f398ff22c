#include "configurator/approval_box.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

class ApprovalBoxTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("remps_approval_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ApprovalBoxTest, ARequestIsPendingUntilCleared) {
  const ApprovalBox box(dir_);
  EXPECT_FALSE(box.Pending().has_value());
  ASSERT_TRUE(box.Request({.version = 12, .omega = {7.5}, .reason = "ok"}));
  EXPECT_EQ(box.Pending(), 12u);
  box.Clear();
  EXPECT_FALSE(box.Pending().has_value());
}

TEST_F(ApprovalBoxTest, VerdictsAreFoundByVersionAndTheLastOneWins) {
  const ApprovalBox box(dir_);
  EXPECT_FALSE(box.Verdict(3).has_value());
  ASSERT_TRUE(box.Give(3, {.approved = false, .reason = "too far"}));
  ASSERT_TRUE(box.Give(4, {.approved = true}));
  const auto rejected = box.Verdict(3);
  ASSERT_TRUE(rejected.has_value());
  EXPECT_FALSE(rejected->approved);
  EXPECT_EQ(rejected->reason, "too far");
  EXPECT_TRUE(box.Verdict(4)->approved);
  ASSERT_TRUE(box.Give(3, {.approved = true}));
  EXPECT_TRUE(box.Verdict(3)->approved);
}

TEST_F(ApprovalBoxTest, GarbageLinesAreIgnoredAndMultiLineReasonsRefused) {
  std::ofstream(dir_ / "approvals.txt") << "nonsense\n5\n5 maybe\n\n";
  const ApprovalBox box(dir_);
  EXPECT_FALSE(box.Verdict(5).has_value());
  EXPECT_FALSE(box.Give(5, {.approved = false, .reason = "a\nb"}));
}

}  // namespace
}  // namespace remps
