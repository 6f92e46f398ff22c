// A secured distributed run (`remps run --security DIR`, 2 actors, shared
// memory) gives the in-process run's metrics.csv, while a participant without
// certificates floods the transition topic with well-formed batches under a
// real actor's id and run id: it never matches the learner, so nothing of it
// is even counted as rejected. Every wait is bounded; every process started
// is stopped.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "common/transport/dds/conversions.h"
#include "common/transport/dds/dds_participant.h"
#include "common/transport/dds/remps_bus.h"
#include "remps_topicsPubSubTypes.h"
#include "tests/run_files.h"
#include "tests/shm_cleanup.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// A batch that would pass every check but the sender's: actor 0's id, the
// run's id, version 0.
wire::TransitionBatch Forged(const std::string& run_id, uint64_t sequence) {
  BatchMessage m{.run_id = run_id,
                 .actor_id = 0,
                 .sequence_number = 1000 + sequence,
                 .batch = TransitionBatch(2, 1, 4)};
  const std::vector<double> s0{1, 0}, s1{0, 1}, a{0};
  for (int i = 0; i < 4; ++i)
    m.batch.Append(s0, a, s1, 2,
                   i == 3 ? DoneFlag::kTerminal : DoneFlag::kRunning, sequence,
                   -0.7);
  wire::TransitionBatch sample;
  ToWire(m, sample);
  return sample;
}

TEST(SecureRunTest,
     ASecuredRunMatchesTheInProcessOneAndAStrangerGetsNothingIn) {
  const fs::path root = fs::temp_directory_path() /
                        ("remps_secure_run_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const auto shm_before = SegmentsNow();
  const std::string remps = std::string(REMPS_BIN_DIR) + "/remps";
  const auto config = WriteChainConfig(root / "config.txt", "secured", 30, 6);
  ASSERT_EQ(std::system((remps + " security init " + (root / "sec").string() +
                         " --actors 2 > /dev/null")
                            .c_str()),
            0);
  ASSERT_EQ(std::system(("timeout 120 " + remps + " run " + config.string() +
                         " --actors 0 --out " + (root / "reference").string() +
                         " > /dev/null 2>&1")
                            .c_str()),
            0);
  const int domain = ReserveTestDomain();
  const fs::path run = root / "secured";
  const pid_t launcher =
      StartLogged({remps, "run", config.string(), "--out", run.string(),
                   "--actors", "2", "--domain", std::to_string(domain),
                   "--security", (root / "sec").string()},
                  root / "run.log");
  uint64_t sent = 0;
  int status = -1;
  {
    auto stranger = DdsParticipant::Create(static_cast<uint32_t>(domain),
                                           REMPS_DDS_PROFILES, "remps_shm");
    ASSERT_TRUE(stranger.has_value()) << stranger.error().message();
    auto batches = (*stranger)->CreateWriter<wire::TransitionBatchPubSubType>(
        topics::kTransitions, topics::kStreamProfile);
    ASSERT_TRUE(batches.has_value());
    // The run id is in bus.txt; the stranger cannot read the parameters.
    ASSERT_TRUE(WaitFor([&] { return fs::exists(run / "bus.txt"); }, 30s));
    std::string run_id;
    std::stringstream bus(Read(run / "bus.txt"));
    for (std::string key, value; bus >> key >> value;)
      if (key == "run_id") run_id = value;
    const auto deadline = std::chrono::steady_clock::now() + 120s;
    while (std::chrono::steady_clock::now() < deadline &&
           waitpid(launcher, &status, WNOHANG) == 0) {
      (void)(*batches)->Write(Forged(run_id, sent++));
      EXPECT_EQ((*batches)->matched_readers(), 0);
      std::this_thread::sleep_for(2ms);  // pacing the flood
    }
  }
  if (status == -1) status = WaitForExit(launcher, 10s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << Read(root / "run.log");
  EXPECT_GT(sent, 0u);
  EXPECT_EQ(MetricsWithoutTimes(run / "metrics.csv"),
            MetricsWithoutTimes(root / "reference" / "metrics.csv"));
  // Not one forged batch reached the learner, not even to be rejected.
  const std::string rejected = Read(run / "rejected_batches.txt");
  EXPECT_NE(rejected.find("impersonation: 0"), std::string::npos) << rejected;
  EXPECT_NE(rejected.find("unassigned episodes: 0"), std::string::npos)
      << rejected;
  // The run says it is secured, and bus.txt names the material, so the
  // monitor finds the run as itself.
  EXPECT_NE(Read(root / "run.log").find("secured with DDS Security"),
            std::string::npos);
  EXPECT_NE(Read(run / "bus.txt").find("security " + (root / "sec").string()),
            std::string::npos);
  RemoveOrphanedSegments(shm_before);
  fs::remove_all(root);
}

// One actor's credential is one actor: a copy of actor-0's material filed as
// actor-7 and run as `remps-actor --actor-id 7` is authenticated as actor 0,
// so its reports under id 7 are ignored and it is never given work.
TEST(SecureRunTest, ACopiedCredentialCannotActAsAnotherActor) {
  const fs::path root = fs::temp_directory_path() /
                        ("remps_impostor_test_" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const auto shm_before = SegmentsNow();
  const std::string bin = REMPS_BIN_DIR;
  // Long enough to outlast the impostor's join; stopped once it was judged.
  const auto config =
      WriteChainConfig(root / "config.txt", "impostor", 100000, 6);
  ASSERT_EQ(std::system((bin + "/remps security init " +
                         (root / "sec").string() + " --actors 1 > /dev/null")
                            .c_str()),
            0);
  fs::copy(root / "sec", root / "stolen", fs::copy_options::recursive);
  fs::rename(root / "stolen" / "actor-0", root / "stolen" / "actor-7");
  const std::string domain = std::to_string(ReserveTestDomain());
  const fs::path run = root / "secured";
  const pid_t launcher =
      StartLogged({bin + "/remps", "run", config.string(), "--out",
                   run.string(), "--actors", "1", "--domain", domain,
                   "--security", (root / "sec").string()},
                  root / "run.log");
  ASSERT_TRUE(WaitFor([&] { return fs::exists(run / "bus.txt"); }, 30s));
  std::string run_id;
  std::stringstream bus(Read(run / "bus.txt"));
  for (std::string key, value; bus >> key >> value;)
    if (key == "run_id") run_id = value;
  const pid_t impostor = StartLogged(
      {bin + "/remps-actor", "--config", config.string(), "--run-id", run_id,
       "--domain", domain, "--profiles", REMPS_DDS_PROFILES, "--security",
       (root / "stolen").string(), "--actor-id", "7"},
      root / "impostor.log");
  const bool judged = WaitFor(
      [&] {
        return Read(root / "run.log")
                   .find(
                       "ignoring the reports of a participant authenticated "
                       "as actor 0 that reports as actor 7") !=
               std::string::npos;
      },
      120s);
  // Iterations after the verdict, in which work would have gone to actor 7.
  const size_t rows_then = Rows(run / "metrics.csv");
  const bool went_on =
      WaitFor([&] { return Rows(run / "metrics.csv") >= rows_then + 5; }, 60s);
  kill(launcher, SIGINT);
  const int status = WaitForExit(launcher, 60s);
  kill(impostor, SIGKILL);
  waitpid(impostor, nullptr, 0);
  EXPECT_TRUE(judged) << Read(root / "run.log") << Read(root / "impostor.log");
  EXPECT_TRUE(went_on);
  EXPECT_TRUE(WIFEXITED(status)) << Read(root / "run.log");
  // No row of actors.csv is actor 7's.
  std::stringstream actors(Read(run / "actors.csv"));
  size_t rows = 0;
  for (std::string line; std::getline(actors, line); ++rows) {
    const size_t comma = line.find(',');
    EXPECT_NE(line.substr(comma + 1, 2), "7,") << line;
  }
  EXPECT_GT(rows, 5u);
  RemoveOrphanedSegments(shm_before);
  fs::remove_all(root);
}

}  // namespace
}  // namespace remps
