// No process outlives its run: a launcher killed with SIGKILL takes its
// children with it, roles started by hand exit when the learner announces the
// run's end, a role that cannot start ends the run, and an actor that finds no
// learner of its run says so. Every run is on a DDS domain of this test's own,
// every wait is bounded, and every process started is stopped.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

// Whether `pid` still runs (a zombie nobody reaped has ended).
bool Alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string pid_text, name, state;
  if (!(stat >> pid_text >> name >> state)) return false;
  return state != "Z" && state != "X";
}

class LifetimeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("remps_lifetime_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    shm_before_ = SegmentsNow();
  }
  void TearDown() override {
    // Reaped before the clean-up: a process killed but not yet gone still maps
    // its segments, which would then be left behind. SIGKILL makes the wait
    // short.
    for (const pid_t pid : started_) {
      if (Alive(pid)) kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    RemoveOrphanedSegments(shm_before_);
    std::filesystem::remove_all(root_);
  }
  // A domain no other test holds (test_domain.h).
  std::string Domain() const { return ReserveTestDomainText(); }
  pid_t Start(const std::vector<std::string>& argv,
              const std::filesystem::path& log) {
    const pid_t pid = StartLogged(argv, log);
    started_.push_back(pid);
    return pid;
  }

  const std::string bin_ = REMPS_BIN_DIR;
  std::filesystem::path root_;
  std::set<std::string> shm_before_;
  std::vector<pid_t> started_;
};

TEST_F(LifetimeTest, KillingTheLauncherStopsEveryProcessOfTheRun) {
  const auto config =
      WriteChainConfig(root_ / "config.txt", "orphans", 100000, 3);
  const auto run = root_ / "run";
  const pid_t launcher = LaunchRun(bin_ + "/remps", config, run, 2, Domain());
  started_.push_back(launcher);
  // The run is under way once its first iterations are written.
  ASSERT_TRUE(WaitFor([&] { return Rows(run / "metrics.csv") >= 3; }, 60s));
  const auto processes = Processes(run);
  ASSERT_EQ(processes.size(), 4u);  // configurator, 2 actors, learner
  kill(launcher, SIGKILL);
  waitpid(launcher, nullptr, 0);
  for (const auto& [role, pid] : processes) {
    EXPECT_TRUE(WaitFor([&, pid = pid] { return !Alive(pid); }, 10s))
        << role << " (pid " << pid << ") outlived its launcher";
  }
}

TEST_F(LifetimeTest, HandStartedRolesExitWhenTheLearnerAnnouncesTheEnd) {
  const auto config = WriteChainConfig(root_ / "config.txt", "by-hand", 3, 5);
  const auto run = root_ / "run";
  std::filesystem::create_directories(run);
  const std::vector<std::string> bus = {"--run-id",   "by-hand-1",
                                        "--domain",   Domain(),
                                        "--profiles", REMPS_DDS_PROFILES};
  auto with = [&](std::string exe, std::vector<std::string> extra) {
    std::vector<std::string> argv = {bin_ + "/" + exe, "--config",
                                     config.string()};
    argv.insert(argv.end(), bus.begin(), bus.end());
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  const pid_t configurator =
      Start(with("remps-configurator", {"--run-dir", run.string()}),
            root_ / "configurator.log");
  const pid_t actor =
      Start(with("remps-actor", {"--actor-id", "0"}), root_ / "actor.log");
  const pid_t learner = Start(
      with("remps-learner", {"--run-dir", run.string(), "--min-actors", "1"}),
      root_ / "learner.log");
  const int learner_status = WaitForExit(learner, 120s);
  ASSERT_TRUE(WIFEXITED(learner_status) && WEXITSTATUS(learner_status) == 0)
      << Read(root_ / "learner.log");
  for (const auto& [name, pid] :
       {std::pair{"configurator", configurator}, std::pair{"actor", actor}}) {
    int status = -1;
    EXPECT_TRUE(WaitFor(
        [&, pid = pid] { return waitpid(pid, &status, WNOHANG) == pid; }, 10s))
        << name << " still runs after the learner ended";
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << name;
    const std::string log = Read(root_ / (std::string(name) + ".log"));
    EXPECT_NE(log.find("stopping: the run ended"), std::string::npos) << log;
  }
}

// Actors started with one and the same command line (no --actor-id) are
// granted ids 0 and 1 by the learner, and the run is the in-process one. The
// configurator's own run directory names the run too (bus.txt).
TEST_F(LifetimeTest, OneActorCommandLineServesEveryHost) {
  const auto config = WriteChainConfig(root_ / "config.txt", "granted", 4, 8);
  ASSERT_EQ(std::system((bin_ + "/remps run " + config.string() +
                         " --actors 0 --out " + (root_ / "reference").string() +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);
  const auto run = root_ / "run", configurator_dir = root_ / "configurator";
  const std::vector<std::string> bus = {
      "--config", config.string(), "--run-id",   "granted-1",
      "--domain", Domain(),        "--profiles", REMPS_DDS_PROFILES};
  auto with = [&](std::string exe, std::vector<std::string> extra) {
    std::vector<std::string> argv = {bin_ + "/" + exe};
    argv.insert(argv.end(), bus.begin(), bus.end());
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  Start(with("remps-configurator", {"--run-dir", configurator_dir.string()}),
        root_ / "configurator.log");
  const pid_t first = Start(with("remps-actor", {}), root_ / "actor-a.log");
  const pid_t second = Start(with("remps-actor", {}), root_ / "actor-b.log");
  const pid_t learner = Start(
      with("remps-learner", {"--run-dir", run.string(), "--min-actors", "2"}),
      root_ / "learner.log");
  const int learner_status = WaitForExit(learner, 120s);
  ASSERT_TRUE(WIFEXITED(learner_status) && WEXITSTATUS(learner_status) == 0)
      << Read(root_ / "learner.log");
  EXPECT_EQ(MetricsWithoutTimes(run / "metrics.csv"),
            MetricsWithoutTimes(root_ / "reference" / "metrics.csv"));
  std::set<std::string> granted;
  for (const pid_t pid : {first, second}) WaitForExit(pid, 20s);
  for (const char* log : {"actor-a.log", "actor-b.log"}) {
    const std::string text = Read(root_ / log);
    const size_t at = text.find("the learner granted actor id ");
    ASSERT_NE(at, std::string::npos) << text;
    granted.insert(text.substr(at + 29, 1));
  }
  EXPECT_EQ(granted, (std::set<std::string>{"0", "1"}));
  const std::string actors = Read(run / "actors.csv");
  EXPECT_NE(actors.find("\n3,0,1,"), std::string::npos) << actors;
  EXPECT_NE(actors.find("\n3,1,1,"), std::string::npos) << actors;
  EXPECT_NE(Read(configurator_dir / "bus.txt").find("run_id granted-1"),
            std::string::npos);
}

TEST_F(LifetimeTest, ASecondActorUnderATakenIdIsToldToExit) {
  const auto config =
      WriteChainConfig(root_ / "config.txt", "twice", 100000, 7);
  const auto run = root_ / "run";
  std::filesystem::create_directories(run);
  const std::string domain = Domain();
  auto with = [&](std::string exe, std::vector<std::string> extra) {
    std::vector<std::string> argv = {
        bin_ + "/" + exe, "--config",   config.string(),
        "--run-id",       "twice-1",    "--domain",
        domain,           "--profiles", REMPS_DDS_PROFILES};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return argv;
  };
  Start(with("remps-configurator", {"--run-dir", run.string()}),
        root_ / "configurator.log");
  const pid_t first =
      Start(with("remps-actor", {"--actor-id", "0"}), root_ / "first.log");
  const pid_t learner = Start(
      with("remps-learner", {"--run-dir", run.string(), "--min-actors", "1"}),
      root_ / "learner.log");
  ASSERT_TRUE(WaitFor([&] { return Rows(run / "metrics.csv") >= 2; }, 60s))
      << Read(root_ / "learner.log");
  // Started by hand, the run is still found from its directory: the learner
  // wrote bus.txt.
  const auto [view, monitor_status] =
      Capture("timeout 60 " + bin_ + "/remps monitor " + run.string() +
              " --once --timeout 20 2>&1");
  EXPECT_EQ(monitor_status, 0) << view;
  EXPECT_NE(view.find("run twice-1"), std::string::npos) << view;
  EXPECT_NE(view.find("configurator  version"), std::string::npos) << view;
  const pid_t second =
      Start(with("remps-actor", {"--actor-id", "0"}), root_ / "second.log");
  const int status = WaitForExit(second, 60s);
  const std::string log = Read(root_ / "second.log");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << log;
  EXPECT_NE(log.find("stopping: actor id 0 is used by another live process"),
            std::string::npos)
      << log;
  EXPECT_NE(Read(root_ / "learner.log").find("impersonation"),
            std::string::npos);
  // The run goes on with the first process.
  const size_t rows = Rows(run / "metrics.csv");
  EXPECT_TRUE(
      WaitFor([&] { return Rows(run / "metrics.csv") > rows + 1; }, 60s));
  EXPECT_TRUE(Alive(first));
  EXPECT_TRUE(Alive(learner));
}

TEST_F(LifetimeTest, ARoleThatCannotStartEndsTheRunWithItsMessage) {
  const auto config = WriteChainConfig(root_ / "config.txt", "broken", 5, 1);
  const auto run = root_ / "run";
  // The configurator cannot append its history to a directory.
  std::filesystem::create_directories(run / "configurations.csv");
  const auto [output, status] = Capture(
      "timeout 60 " + bin_ + "/remps run " + config.string() + " --out " +
      run.string() + " --actors 1 --domain " + Domain() + " 2>&1");
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("configurations.csv"), std::string::npos) << output;
  EXPECT_NE(output.find("remps-configurator (pid "), std::string::npos)
      << output;
  EXPECT_NE(output.find("before the run ended"), std::string::npos) << output;
}

TEST_F(LifetimeTest, AnActorThatFindsNoLearnerOfItsRunSaysSoAndExits) {
  const auto config = WriteChainConfig(root_ / "config.txt", "alone", 5, 1);
  const auto [output, status] = Capture(
      "timeout 60 " + bin_ + "/remps-actor --config " + config.string() +
      " --run-id no-such-run --domain " + Domain() + " --profiles " +
      REMPS_DDS_PROFILES + " --learner-timeout 1 2>&1");
  EXPECT_EQ(status, 1) << output;
  EXPECT_NE(output.find("no learner of run no-such-run was heard of"),
            std::string::npos)
      << output;
}

}  // namespace
}  // namespace remps
