#include "common/base/run_dir_lock.h"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "common/base/status_matchers.h"

namespace remps {
namespace {

using ::testing::HasSubstr;

class RunDirLockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("run_dir_lock_" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override {
    unsetenv("REMPS_RUN_DIR_LOCK_FD");
    std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
};

TEST_F(RunDirLockTest, ASecondHolderIsRefusedWithTheFirstOnesPid) {
  auto first = RunDirLock::Acquire(dir_);
  ASSERT_TRUE(first.has_value()) << first.error().message();
  EXPECT_TRUE(std::filesystem::is_directory(dir_));  // made on the way
  const auto second = RunDirLock::Acquire(dir_);
  ASSERT_FALSE(second.has_value());
  EXPECT_EQ(second.error().code(), ErrorCode::kFailedPrecondition);
  EXPECT_THAT(second.error().message(),
              HasSubstr("in use by process " + std::to_string(getpid())));
  EXPECT_THAT(second.error().message(), HasSubstr(dir_.string()));
}

TEST_F(RunDirLockTest, TheLockGoesWithItsHolder) {
  { ASSERT_TRUE(RunDirLock::Acquire(dir_).has_value()); }
  // The lock file stays behind and holds nothing.
  EXPECT_TRUE(std::filesystem::exists(dir_ / "run.lock"));
  EXPECT_TRUE(RunDirLock::Acquire(dir_).has_value());
}

// A child process that runs `before` (in the child), takes the lock of `dir`
// and waits to be killed; Start() returns once the child holds it.
class LockHoldingChild {
 public:
  bool Start(
      const std::filesystem::path& dir,
      const std::function<void()>& before = [] {}) {
    if (pipe(ready_) != 0) return false;
    pid_ = fork();
    if (pid_ == 0) {
      before();
      auto lock = RunDirLock::Acquire(dir);
      const char byte = lock.has_value() ? 1 : 0;
      (void)!write(ready_[1], &byte, 1);
      pause();  // until killed
      _exit(0);
    }
    char byte = 0;
    return read(ready_[0], &byte, 1) == 1 && byte == 1;
  }
  void Kill() {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    close(ready_[0]);
    close(ready_[1]);
  }
  pid_t pid() const { return pid_; }

  // While the child lives, taking the lock is refused naming it; once it is
  // killed, the lock is free.
  void ExpectItHoldsTheLockUntilKilled(const std::filesystem::path& dir) {
    const auto refused = RunDirLock::Acquire(dir);
    ASSERT_FALSE(refused.has_value());
    EXPECT_THAT(refused.error().message(),
                HasSubstr("process " + std::to_string(pid_)));
    Kill();
    EXPECT_TRUE(RunDirLock::Acquire(dir).has_value());
  }

 private:
  int ready_[2] = {-1, -1};
  pid_t pid_ = -1;
};

TEST_F(RunDirLockTest, AProcessKilledWhileHoldingItReleasesIt) {
  LockHoldingChild child;
  ASSERT_TRUE(child.Start(dir_));
  child.ExpectItHoldsTheLockUntilKilled(dir_);
}

// A launcher hands its lock to the learner it starts: the learner adopts it,
// and the directory stays locked while the launcher's copy is gone.
TEST_F(RunDirLockTest, AChildAdoptsTheLockItsParentHandedDown) {
  auto parent_lock = RunDirLock::Acquire(dir_);
  ASSERT_TRUE(parent_lock.has_value());
  LockHoldingChild child;
  ASSERT_TRUE(child.Start(dir_, [&] { parent_lock->HandToChild(); }));
  // The parent's copy goes; the child's keeps the directory locked.
  *parent_lock = std::move(*RunDirLock::Acquire(dir_ / "elsewhere"));
  child.ExpectItHoldsTheLockUntilKilled(dir_);
}

TEST_F(RunDirLockTest, ADescriptorOfAnotherFileIsNotAdopted) {
  auto held = RunDirLock::Acquire(dir_);
  ASSERT_TRUE(held.has_value());
  const std::filesystem::path other = dir_ / "other";
  std::ofstream(other) << "x";
  const int fd = open(other.c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  setenv("REMPS_RUN_DIR_LOCK_FD", std::to_string(fd).c_str(), 1);
  EXPECT_FALSE(RunDirLock::Acquire(dir_).has_value());
  setenv("REMPS_RUN_DIR_LOCK_FD", "not a number", 1);
  EXPECT_FALSE(RunDirLock::Acquire(dir_).has_value());
  close(fd);
}

TEST_F(RunDirLockTest, AProbeTellsALiveRunFromAStoppedOneAndTakesNothing) {
  EXPECT_EQ(RunDirLock::Probe(dir_), RunDirLock::Holding::kNoLockFile);
  {
    auto held = RunDirLock::Acquire(dir_);
    ASSERT_TRUE(held.has_value());
    EXPECT_EQ(RunDirLock::Probe(dir_), RunDirLock::Holding::kHeld);
  }
  EXPECT_EQ(RunDirLock::Probe(dir_), RunDirLock::Holding::kFree);
  EXPECT_TRUE(RunDirLock::Acquire(dir_).has_value());  // the probe kept none
}

TEST_F(RunDirLockTest, ADirectoryThatCannotBeMadeIsAnError) {
  std::ofstream(dir_.string() + "_file") << "x";
  const auto refused =
      RunDirLock::Acquire(std::filesystem::path(dir_.string() + "_file") / "d");
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code(), ErrorCode::kIo);
  std::filesystem::remove(dir_.string() + "_file");
}

}  // namespace
}  // namespace remps
