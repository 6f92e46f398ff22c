// The operator's side of a distributed run: `remps monitor` attached to a live
// run shows the learner, the configurator and every actor; the per-iteration
// figures land in the run directory; with manual approval the run advances only
// on `remps approve`, and a rejection stops it with the operator's reason.
// Every run is on a DDS domain of this test's own, every wait bounded, and the
// runs' processes and shared-memory files are gone at the end.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

class OperationsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("remps_operations_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    segments_ = SegmentsNow();
  }
  void TearDown() override {
    RemoveOrphanedSegments(segments_);
    std::filesystem::remove_all(root_);
  }

  std::filesystem::path Config(const std::string& extra, int iterations) {
    return WriteChainConfig(root_ / "config.txt", "operations", iterations, 3,
                            extra);
  }

  // A domain no other test holds (test_domain.h), one per `slot`.
  std::string Domain(int slot) {
    auto [entry, fresh] = domains_.try_emplace(slot);
    if (fresh) entry->second = ReserveTestDomainText();
    return entry->second;
  }
  std::map<int, std::string> domains_;

  const std::string remps_ = std::string(REMPS_BIN_DIR) + "/remps";
  std::filesystem::path root_;
  std::set<std::string> segments_;
};

TEST_F(OperationsTest, MonitorShowsEveryProcessOfALiveRun) {
  const auto run = root_ / "live";
  const pid_t launcher =
      LaunchRun(remps_, Config("", 100000), run, 2, Domain(0));
  ASSERT_TRUE(WaitFor([&] { return Rows(run / "metrics.csv") >= 3; }, 120s))
      << "the run did not reach its second iteration";
  const auto [view, status] = Capture("timeout 60 " + remps_ + " monitor " +
                                      run.string() + " --once --timeout 30");
  EXPECT_EQ(status, 0) << view;
  EXPECT_NE(view.find("learner       iteration"), std::string::npos) << view;
  EXPECT_NE(view.find("live actors 2"), std::string::npos) << view;
  EXPECT_NE(view.find("configurator  version"), std::string::npos) << view;
  EXPECT_NE(view.find("\n     0 "), std::string::npos) << view;  // actor 0
  EXPECT_NE(view.find("\n     1 "), std::string::npos) << view;  // actor 1
  ASSERT_EQ(kill(launcher, SIGINT), 0);
  const int exit_status = WaitForExit(launcher, 60s);
  EXPECT_TRUE(WIFEXITED(exit_status) && WEXITSTATUS(exit_status) == 130);

  // The same figures, one row per finished iteration, in the run directory.
  const size_t iterations = Rows(run / "metrics.csv") - 1;
  EXPECT_GE(Rows(run / "status.csv") - 1, iterations);
  EXPECT_NE(Read(run / "status.csv").find("ingest_per_second"),
            std::string::npos);
  // Each projection says how many times it evaluated its objective.
  const std::vector<std::string> evaluations =
      Column(run / "status.csv", "projection_evaluations");
  ASSERT_GE(evaluations.size(), iterations);
  for (const std::string& count : evaluations)
    EXPECT_GE(std::stoi(count), 1) << "projection_evaluations " << count;
  // Every actor from the second iteration on (the first may start with one).
  EXPECT_GE(Rows(run / "actors.csv") - 1, 2 * (iterations - 1));
}

TEST_F(OperationsTest, MonitorWithNobodyOnTheDomainSaysSo) {
  const auto [view, status] =
      Capture("timeout 60 " + remps_ + " monitor --domain " + Domain(1) +
              " --profiles " + REMPS_DDS_PROFILES + " --once --timeout 1 2>&1");
  EXPECT_EQ(status, 1);
  EXPECT_NE(view.find("no remps process heard of"), std::string::npos) << view;
  const auto [usage, bad] = Capture(remps_ + " monitor 2>&1");
  EXPECT_EQ(bad, 2);
  EXPECT_NE(usage.find("--domain"), std::string::npos) << usage;
  // A run directory that does not exist is named before the wait.
  const auto [missing, failed] = Capture("timeout 60 " + remps_ + " monitor " +
                                         (root_ / "nope").string() +
                                         " --timeout 1 2>&1");
  EXPECT_EQ(failed, 1);
  EXPECT_NE(missing.find("there is no run directory '" +
                         (root_ / "nope").string() + "' (yet)"),
            std::string::npos)
      << missing;
}

// Every subcommand, however it parses the rest of its flags, prints the
// version and the instruction set the build needs.
TEST_F(OperationsTest, EveryCommandTakesVersion) {
  for (const std::string command :
       {"demo", "run", "monitor", "approve", "plot", "aggregate",
        "environments", "collect", "fit", "evaluate", "sweep", "racing-sweep",
        "torcs-sweep", "scr-server", "chain-surface", "security",
        "security init"}) {
    const auto [said, status] =
        Capture(remps_ + " " + command + " --version 2>&1");
    EXPECT_EQ(status, 0) << command << ": " << said;
    EXPECT_NE(said.find("(built for "), std::string::npos)
        << command << ": " << said;
  }
}

TEST_F(OperationsTest, ManualApprovalGatesEveryConfiguration) {
  const auto run = root_ / "approved";
  const pid_t launcher =
      LaunchRun(remps_, Config("configurator { manual_approval: true }", 2),
                run, 1, Domain(0));
  for (int version = 0; version < 2; ++version) {
    ASSERT_TRUE(WaitFor(
        [&] {
          return Read(run / "pending_configuration.txt")
              .starts_with("version " + std::to_string(version) + "\n");
        },
        60s))
        << "no configuration " << version << " waits for approval";
    // Nothing is applied before the verdict.
    EXPECT_EQ(Rows(run / "configurations.csv"), 1u + version);
    const auto [said, status] =
        Capture("timeout 30 " + remps_ + " approve " + run.string());
    ASSERT_EQ(status, 0) << said;
    EXPECT_NE(said.find("approved"), std::string::npos);
  }
  const int exit_status = WaitForExit(launcher, 120s);
  ASSERT_TRUE(WIFEXITED(exit_status));
  EXPECT_EQ(WEXITSTATUS(exit_status), 0);
  EXPECT_EQ(Rows(run / "metrics.csv"), 3u);
  EXPECT_NE(Read(run / "configurations.csv").find("applied"),
            std::string::npos);
}

TEST_F(OperationsTest, ARejectionStopsTheRunWithTheOperatorsReason) {
  const auto run = root_ / "rejected";
  const auto log = root_ / "rejected.log";
  const pid_t launcher = fork();
  if (launcher == 0) {
    const int fd = ::creat(log.c_str(), 0644);
    ::dup2(fd, STDERR_FILENO);
    const std::string config =
        Config("configurator { manual_approval: true }", 3).string();
    const std::string domain = Domain(1);
    execl(remps_.c_str(), remps_.c_str(), "run", config.c_str(), "--out",
          run.c_str(), "--actors", "1", "--domain", domain.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_TRUE(WaitFor(
      [&] {
        return std::filesystem::exists(run / "pending_configuration.txt");
      },
      60s));
  const auto [said, status] = Capture("timeout 30 " + remps_ + " approve " +
                                      run.string() + " --reject 'too far'");
  ASSERT_EQ(status, 0) << said;
  const int exit_status = WaitForExit(launcher, 120s);
  ASSERT_TRUE(WIFEXITED(exit_status));
  EXPECT_EQ(WEXITSTATUS(exit_status), 1);
  EXPECT_NE(Read(log).find("rejected by the operator: too far"),
            std::string::npos)
      << Read(log);
  const auto [nothing, none] =
      Capture(remps_ + " approve " + run.string() + " 2>&1");
  EXPECT_EQ(none, 1);
  EXPECT_NE(nothing.find("is not running"), std::string::npos) << nothing;
}

// A run stopped while its configurator waited (killed: no summary.txt, its
// pending request left behind) takes no verdict: nobody would read it.
TEST_F(OperationsTest, ApprovingAStoppedRunIsRefused) {
  const auto run = root_ / "stopped";
  std::filesystem::create_directories(run);
  std::ofstream(run / "pending_configuration.txt")
      << "version 3\nomega 1.5\nreason closer\n";
  std::ofstream(run / "run.lock") << "12345\n";  // nobody holds it
  const auto [said, status] =
      Capture(remps_ + " approve " + run.string() + " 2>&1");
  EXPECT_EQ(status, 1);
  EXPECT_NE(said.find("is not running"), std::string::npos) << said;
  EXPECT_FALSE(std::filesystem::exists(run / "approvals.txt"));
  const auto [missing, refused] =
      Capture(remps_ + " approve " + (root_ / "nope").string() + " 2>&1");
  EXPECT_EQ(refused, 1);
  EXPECT_NE(missing.find("there is no run directory"), std::string::npos)
      << missing;
}

}  // namespace
}  // namespace remps
