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
                         " --actors 0 --out " + (root / "reference").string() +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);

  const std::string domain = std::to_string(200 + ::getpid() % 30);
  const pid_t launcher = LaunchRun(remps, config, root / "faulty", 3, domain);
  // Once the first iteration is in metrics.csv, kill actor 1 without warning.
  ASSERT_TRUE(WaitFor(
      [&] {
        return Rows(root / "faulty" / "metrics.csv") >= 2 &&
               Processes(root / "faulty").count("actor 1");
      },
      120s))
      << "the run did not reach its first iteration";
  ASSERT_EQ(kill(Processes(root / "faulty")["actor 1"], SIGKILL), 0);
  const int status = WaitForExit(launcher, 120s);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(MetricsWithoutTimes(root / "faulty" / "metrics.csv"),
            MetricsWithoutTimes(root / "reference" / "metrics.csv"));
  RemoveOrphanedSegments(before);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace remps
