// The configurator killed mid-run: the learner waits (no configuration reaches
// an actor without it), and when a new configurator starts it reloads the
// decision history and the run completes with the results of an uninterrupted
// in-process run. Then SIGINT of `remps run`: every process it started is gone
// and left no shared-memory files.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

class ConfiguratorFaultTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("remps_configurator_fault_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    std::ofstream(root_ / "config.txt") << R"pb(
      name: "configurator-fault"
      environment {
        cartpole {}
        initial_omega: 8
      }
      policy { linear_softmax {} }
      algorithm { remps { epsilon: 0.001 projection: PROJECTION_STATE_KERNEL } }
      transitions_per_iteration: 40000
      iterations: 8
      seed: 17
    )pb";
    before_ = SegmentsNow();
  }
  void TearDown() override {
    RemoveOrphanedSegments(before_);
    std::filesystem::remove_all(root_);
  }

  std::filesystem::path root_;
  std::set<std::string> before_;
  const std::string remps_ = std::string(REMPS_BIN_DIR) + "/remps";
};

TEST_F(ConfiguratorFaultTest,
       TheRunWaitsForARestartedConfiguratorAndIsUnchanged) {
  ASSERT_EQ(
      std::system(("timeout 120 " + remps_ + " run " +
                   (root_ / "config.txt").string() + " --actors 0 --out " +
                   (root_ / "reference").string() + " > /dev/null 2>&1")
                      .c_str()),
      0);
  const auto run = root_ / "run";
  const std::string domain = ReserveTestDomainText();
  const pid_t launcher =
      LaunchRun(remps_, root_ / "config.txt", run, 2, domain);
  ASSERT_TRUE(WaitFor([&] { return Rows(run / "metrics.csv") >= 3; }, 120s));
  const pid_t configurator = Processes(run)["configurator"];
  ASSERT_GT(configurator, 0);
  ASSERT_EQ(kill(configurator, SIGKILL), 0);
  // A new configurator, as an operator would start it, with the same arguments.
  const std::string run_id = "configurator-fault-" + std::to_string(launcher);
  const std::string bin = std::string(REMPS_BIN_DIR) + "/remps-configurator";
  const pid_t restarted = fork();
  if (restarted == 0) {
    const std::string config = (run / "launch_config.txt").string(),
                      dir = run.string();
    execl(bin.c_str(), bin.c_str(), "--config", config.c_str(), "--run-id",
          run_id.c_str(), "--domain", domain.c_str(), "--profiles",
          REMPS_DDS_PROFILES, "--run-dir", dir.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // WaitForExit stops the run with SIGTERM if it has not ended in time, so
  // that a failure leaves no process behind.
  const int status = WaitForExit(launcher, 120s);
  kill(restarted, SIGTERM);
  waitpid(restarted, nullptr, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(MetricsWithoutTimes(run / "metrics.csv"),
            MetricsWithoutTimes(root_ / "reference" / "metrics.csv"));
}

TEST_F(ConfiguratorFaultTest, SigintStopsEveryProcessAndLeavesNoSharedMemory) {
  const auto run = root_ / "interrupted";
  const std::string domain = ReserveTestDomainText();
  const pid_t launcher =
      LaunchRun(remps_, root_ / "config.txt", run, 2, domain);
  ASSERT_TRUE(WaitFor([&] { return Rows(run / "metrics.csv") >= 2; }, 120s));
  const auto pids = Processes(run);
  ASSERT_EQ(pids.size(), 4u);
  // The shared-memory files this run's processes use (other tests may run
  // alongside and have files of their own).
  std::set<std::string> ours;
  for (const auto& [role, pid] : pids) {
    std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
    for (std::string line; std::getline(maps, line);) {
      const size_t at = line.find("/dev/shm/");
      if (at != std::string::npos) ours.insert(line.substr(at + 9));
    }
  }
  ASSERT_FALSE(ours.empty());
  ASSERT_EQ(kill(launcher, SIGINT), 0);
  int status = -1;
  ASSERT_TRUE(WaitFor(
      [&] { return waitpid(launcher, &status, WNOHANG) == launcher; }, 60s));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  for (const auto& [role, pid] : pids) {
    EXPECT_NE(kill(pid, 0), 0) << role << " is still running";
  }
  // Every process ended through SIGTERM and deleted its participant: none of
  // its segments is left.
  for (const auto& name : ours) {
    EXPECT_FALSE(std::filesystem::exists("/dev/shm/" + name))
        << name << " was left behind";
  }
}

}  // namespace
}  // namespace remps
