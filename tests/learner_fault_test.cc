// SIGKILL of the learner in the middle of a distributed run, then `remps run
// --resume`: the resumed run continues from the last checkpoint and ends with
// exactly the results of an uninterrupted in-process run. Every wait is
// bounded; shared-memory files the killed learner leaves are removed.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

TEST(LearnerFaultTest, AKilledLearnerResumesFromItsCheckpoint) {
  const auto root = std::filesystem::temp_directory_path() /
                    ("remps_learner_fault_test_" + std::to_string(::getpid()));
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  const auto config = root / "config.txt";
  std::ofstream(config) << R"pb(
    name: "learner-fault"
    environment {
      cartpole {}
      initial_omega: 8
    }
    policy { linear_softmax {} }
    algorithm { remps { epsilon: 0.001 projection: PROJECTION_STATE_KERNEL } }
    transitions_per_iteration: 40000
    iterations: 8
    seed: 13
  )pb";
  const std::string remps = std::string(REMPS_BIN_DIR) + "/remps";
  const auto before = SegmentsNow();
  ASSERT_EQ(std::system(("timeout 120 " + remps + " run " + config.string() +
                         " --actors 0 --out " + (root / "reference").string() +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);
  const auto run = root / "killed";
  const std::string domain = ReserveTestDomainText();
  const pid_t launcher = LaunchRun(remps, config, run, 2, domain);
  ASSERT_TRUE(WaitFor(
      [&] {
        return Rows(run / "metrics.csv") >= 3 &&
               Processes(run).count("learner");
      },
      120s))
      << "the run did not reach its second iteration";
  ASSERT_EQ(kill(Processes(run)["learner"], SIGKILL), 0);
  const int status = WaitForExit(launcher, 120s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 0)
      << "the killed run looked fine";
  const std::string domain2 = ReserveTestDomainText();
  EXPECT_EQ(
      std::system(("timeout 120 " + remps + " run " + config.string() +
                   " --resume " + run.string() + " --actors 2 --domain " +
                   domain2 + " > " + (root / "resume.log").string() + " 2>&1")
                      .c_str()),
      0)
      << Read(root / "resume.log");
  EXPECT_EQ(MetricsWithoutTimes(run / "metrics.csv"),
            MetricsWithoutTimes(root / "reference" / "metrics.csv"));
  RemoveOrphanedSegments(before);
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace remps
