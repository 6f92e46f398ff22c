// SIGKILL of an actor in the middle of a distributed run: the learner notices
// its silence, hands its episodes to the other actors, and the run completes
// with exactly the results of an in-process run — no sample lost or counted
// twice. Every wait is bounded; the shared-memory files the killed actor could
// not remove are removed.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"

namespace remps {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

TEST(ActorFaultTest, KilledActorsEpisodesAreRedoneAndTheRunIsUnchanged) {
  const auto root = std::filesystem::temp_directory_path() /
                    ("remps_actor_fault_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  const auto config = root / "config.txt";
  std::ofstream(config) << R"pb(
    name: "fault"
    environment {
      cartpole {}
      initial_omega: 8
    }
    policy { linear_softmax {} }
    algorithm { remps { epsilon: 0.001 projection: PROJECTION_STATE_KERNEL } }
    transitions_per_iteration: 60000
    iterations: 6
    seed: 11
  )pb";
  const std::string remps = std::string(REMPS_BIN_DIR) + "/remps";
  const auto before = SegmentsNow();
  ASSERT_EQ(std::system(("timeout 120 " + remps + " run " + config.string() +
                         " --out " + (root / "reference").string() +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);

  const std::string domain = std::to_string(200 + ::getpid() % 30);
  const pid_t launcher = fork();
  if (launcher == 0) {
    const std::string out = (root / "faulty").string();
    execl(remps.c_str(), remps.c_str(), "run", config.c_str(), "--out",
          out.c_str(), "--actors", "3", "--domain", domain.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // Once the first iteration is in metrics.csv, kill actor 1 without warning.
  const auto deadline = Clock::now() + 120s;
  pid_t victim = 0;
  while (victim == 0 && Clock::now() < deadline) {
    const std::string metrics = Read(root / "faulty" / "metrics.csv");
    const std::string processes = Read(root / "faulty" / "processes.txt");
    const size_t at = processes.find("actor 1 ");
    if (std::count(metrics.begin(), metrics.end(), '\n') >= 2 &&
        at != std::string::npos) {
      victim = std::stoi(processes.substr(at + 8));
    } else {
      std::this_thread::sleep_for(
          20ms);  // polling a file, bounded by the deadline
    }
  }
  ASSERT_NE(victim, 0) << "the run did not reach its first iteration";
  ASSERT_EQ(kill(victim, SIGKILL), 0);
  int status = -1;
  while (Clock::now() < deadline && waitpid(launcher, &status, WNOHANG) == 0) {
    std::this_thread::sleep_for(20ms);
  }
  if (waitpid(launcher, &status, WNOHANG) == 0 && !WIFEXITED(status)) {
    kill(launcher, SIGTERM);
    waitpid(launcher, &status, 0);
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(MetricsWithoutTimes(root / "faulty" / "metrics.csv"),
            MetricsWithoutTimes(root / "reference" / "metrics.csv"));
  RemoveOrphanedSegments(before);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace remps
