// SIGKILL of an actor in the middle of a distributed run: the learner notices
// its silence, hands its episodes to the other actors, and the run completes
// with exactly the results of an in-process run — no sample lost or counted
// twice; an actor restarted with the same arguments rejoins. Every wait is
// bounded; the shared-memory files the killed actor could not remove are
// removed.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include "common/transport/dds/shared_memory_files.h"
#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;

// Whether `log` shows Fast DDS 2.9 giving up on a shared-memory mutex that a
// process killed with SIGKILL held (it aborts the processes that wait on it).
bool KilledByASharedMemoryMutex(const std::string& log) {
  return log.find("Interprocess mutex timeout when locking") !=
         std::string::npos;
}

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

  const std::string domain = ReserveTestDomainText();
  const auto log = root / "faulty.log";
  const pid_t launcher = StartLogged(
      {remps, "run", config.string(), "--out", (root / "faulty").string(),
       "--actors", "3", "--domain", domain},
      log);
  // Once the first iteration is in metrics.csv, kill actor 0 without
  // warning, and actor 1 once the launcher has said so.
  ASSERT_TRUE(WaitFor(
      [&] {
        return Rows(root / "faulty" / "metrics.csv") >= 2 &&
               Processes(root / "faulty").count("actor 1");
      },
      120s))
      << "the run did not reach its first iteration";
  auto processes = Processes(root / "faulty");
  const pid_t first = processes["actor 0"], second = processes["actor 1"];
  const std::string first_named = "remps-actor 0 (pid " +
                                  std::to_string(first) +
                                  ") was killed by signal 9",
                    second_named = "remps-actor 1 (pid " +
                                   std::to_string(second) +
                                   ") was killed by signal 9";
  ASSERT_EQ(kill(first, SIGKILL), 0);
  ASSERT_TRUE(WaitFor(
      [&] { return Read(log).find(first_named) != std::string::npos; }, 30s))
      << Read(log);
  ASSERT_EQ(kill(second, SIGKILL), 0);
  const int status = WaitForExit(launcher, 120s);
  ASSERT_TRUE(WIFEXITED(status)) << Read(log);
  const bool aborted =
      WEXITSTATUS(status) != 0 && KilledByASharedMemoryMutex(Read(log));
  if (aborted) {
    // Fast DDS 2.9 aborted a process: an actor died holding a shared-memory
    // mutex (docs/operations.md, "A process aborted by a killed actor"). What
    // the docs tell an operator to do must then lose nothing: the resumed run
    // ends with the same metrics.
    const auto resumed = root / "resumed.log";
    const pid_t again = StartLogged(
        {remps, "run", config.string(), "--resume", (root / "faulty").string(),
         "--actors", "2", "--domain", ReserveTestDomainText()},
        resumed);
    const int resumed_status = WaitForExit(again, 120s);
    ASSERT_TRUE(WIFEXITED(resumed_status) && WEXITSTATUS(resumed_status) == 0)
        << Read(resumed);
  } else {
    EXPECT_EQ(WEXITSTATUS(status), 0) << Read(log);
  }
  // Each dead actor named by its own id, not by its place among the living
  // (unless the run was stopped before the launcher saw the second one die).
  if (!aborted) {
    EXPECT_NE(Read(log).find(second_named), std::string::npos) << Read(log);
  }
  EXPECT_EQ(MetricsWithoutTimes(root / "faulty" / "metrics.csv"),
            MetricsWithoutTimes(root / "reference" / "metrics.csv"));
  // The killed actors' data-sharing pools went with the run.
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    EXPECT_FALSE(IsDataSharingFileOf(name, first) ||
                 IsDataSharingFileOf(name, second))
        << "left behind: " << name;
  }
  RemoveOrphanedSegments(before);
  std::filesystem::remove_all(root);
}

// The rows of actors.csv for `actor`: (iteration, live, transitions).
std::vector<std::array<uint64_t, 3>> ActorRows(const std::filesystem::path& run,
                                               uint32_t actor) {
  std::vector<std::array<uint64_t, 3>> rows;
  std::stringstream in(Read(run / "actors.csv"));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    std::string iteration, id, live, transitions;
    if (std::getline(cells, iteration, ',') && std::getline(cells, id, ',') &&
        std::getline(cells, live, ',') &&
        std::getline(cells, transitions, ',') && std::stoul(id) == actor) {
      rows.push_back({std::stoull(iteration), std::stoull(live),
                      std::stoull(transitions)});
    }
  }
  return rows;
}

// One try of the rejoin scenario in `root`: a run of two actors, actor 1
// killed with SIGKILL and started again by hand.
struct RejoinTry {
  bool rejoined = false;
  bool aborted = false;  // Fast DDS gave up on a shared-memory mutex
  std::string diagnostics;
  std::vector<std::string> rejected;  // status.csv's rejected_batches
};

RejoinTry TryRejoin(const std::filesystem::path& root) {
  RejoinTry result;
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  const auto config =
      WriteChainConfig(root / "config.txt", "rejoin", 100000, 13);
  const std::string remps = std::string(REMPS_BIN_DIR) + "/remps";
  const auto run = root / "run";
  const auto launch_log = root / "launch.log";
  const pid_t launcher =
      StartLogged({remps, "run", config.string(), "--out", run.string(),
                   "--actors", "2", "--domain", ReserveTestDomainText()},
                  launch_log);
  if (!WaitFor([&] { return Rows(run / "actors.csv") >= 6; }, 120s)) {
    result.diagnostics = "the run did not start:\n" + Read(launch_log);
    kill(launcher, SIGINT);
    WaitForExit(launcher, 60s);
    return result;
  }
  kill(Processes(run)["actor 1"], SIGKILL);
  // The replacement, started as an operator would: the run's own arguments
  // (bus.txt, launch_config.txt) and the dead actor's id.
  std::map<std::string, std::string> bus;
  {
    std::stringstream in(Read(run / "bus.txt"));
    for (std::string key, value; in >> key >> value;) bus[key] = value;
  }
  const std::string bin = std::string(REMPS_BIN_DIR) + "/remps-actor";
  const auto restarted_log = root / "restarted_actor.log";
  const pid_t restarted =
      StartLogged({bin, "--config", (run / "launch_config.txt").string(),
                   "--run-id", bus["run_id"], "--actor-id", "1", "--domain",
                   bus["domain"], "--profiles", bus["profiles"]},
                  restarted_log);
  // Rejoined: a row where actor 1 is live with transitions of the new process,
  // whose count starts from 0: after a row where the learner counted it dead,
  // or below the count of the killed process (the learner may hand the id
  // over before an iteration ends with actor 1 dead).
  result.rejoined = WaitFor(
      [&] {
        bool dead = false;
        uint64_t most = 0;
        for (const auto& row : ActorRows(run, 1)) {
          dead = dead || row[1] == 0;
          if (row[1] == 1 && row[2] > 0 && (dead || row[2] < most)) return true;
          most = std::max(most, row[2]);
        }
        return false;
      },
      60s);
  kill(launcher, SIGINT);
  WaitForExit(launcher, 60s);
  kill(restarted, SIGTERM);
  WaitForExit(restarted, 30s);
  result.aborted = KilledByASharedMemoryMutex(Read(launch_log));
  const std::string actors = Read(run / "actors.csv");
  result.diagnostics =
      "launcher's output:\n" + Read(launch_log) +
      "\nrestarted actor's output:\n" + Read(restarted_log) +
      "\nlast rows of actors.csv:\n" +
      actors.substr(actors.size() > 2000 ? actors.size() - 2000 : 0);
  result.rejected = Column(run / "status.csv", "rejected_batches");
  return result;
}

TEST(ActorFaultTest, ARestartedActorRejoinsTheRun) {
  const auto root = std::filesystem::temp_directory_path() /
                    ("remps_actor_rejoin_test_" + std::to_string(::getpid()));
  const auto before = SegmentsNow();
  RejoinTry outcome = TryRejoin(root / "first");
  if (!outcome.rejoined && outcome.aborted) {
    // The kill aborted the learner inside Fast DDS (docs/operations.md, "A
    // process aborted by a killed actor"): the run had ended before a
    // rejoin could be seen. Once more, from the start.
    outcome = TryRejoin(root / "second");
  }
  RemoveOrphanedSegments(before);
  EXPECT_TRUE(outcome.rejoined) << outcome.diagnostics;
  // Its batches were taken: nothing was rejected (as an impersonation or a
  // repeated sequence number).
  ASSERT_FALSE(outcome.rejected.empty());
  EXPECT_EQ(outcome.rejected.back(), "0") << outcome.diagnostics;
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace remps
