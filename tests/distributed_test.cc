// The distributed runtime end to end: `remps run --actors N` starts a learner,
// a configurator and N actor processes over shared memory on a DDS domain of
// this test's own, and must reproduce the in-process run exactly, whatever N.
// Every run is bounded by `timeout`; the launcher stops and reaps every process
// it started.

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/base/run_dir_lock.h"
#include "tests/run_files.h"
#include "tests/test_domain.h"

namespace remps {
namespace {

std::vector<std::vector<std::string>> ReadCsv(
    const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

class DistributedTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = std::filesystem::temp_directory_path() /
            ("remps_distributed_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
    WriteChainConfig(root_ / "config.txt", "distributed", 4, 7);
  }
  void TearDown() override { std::filesystem::remove_all(root_); }

  // Runs `remps run` (in-process when actors == 0) and returns its exit status.
  int Run(const std::string& name, int actors, const std::string& extra = "") {
    std::string command = "timeout 120 " + std::string(REMPS_BIN_DIR) +
                          "/remps run " + (root_ / "config.txt").string() +
                          " --out " + (root_ / name).string() + " --actors " +
                          std::to_string(actors) + " " + extra;
    if (actors > 0) {
      // A domain no other test holds, different for each run.
      last_domain_ = ReserveTestDomainText();
      command += " --domain " + last_domain_;
    }
    command += " > " + (root_ / (name + ".log")).string() + " 2>&1";
    return std::system(command.c_str());
  }

  // metrics.csv without the timing columns, which legitimately differ.
  std::vector<std::vector<std::string>> Metrics(const std::string& name) {
    auto rows = ReadCsv(root_ / name / "metrics.csv");
    std::vector<size_t> keep;
    for (size_t c = 0; !rows.empty() && c < rows[0].size(); ++c) {
      if (rows[0][c].find("_s") == std::string::npos) keep.push_back(c);
    }
    for (auto& row : rows) {
      std::vector<std::string> kept;
      for (size_t c : keep) kept.push_back(c < row.size() ? row[c] : "");
      row = kept;
    }
    return rows;
  }

  std::filesystem::path root_;
  std::string last_domain_;  // of the last distributed run
};

// The files a run on `domain` may leave in /dev/shm: Fast DDS's ports of the
// domain, remps's participant-id claims.
std::vector<std::string> DomainFilesInShm(int domain) {
  std::vector<std::string> left;
  const int first = 7400 + 250 * domain, last = first + 249;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    int port = 0;
    if ((std::sscanf(name.c_str(), "fastrtps_port%d", &port) == 1 ||
         std::sscanf(name.c_str(), "sem.fastrtps_port%d", &port) == 1) &&
        port >= first && port <= last) {
      left.push_back(name);
    }
    if (name.starts_with("remps_participant_" + std::to_string(domain) + "_"))
      left.push_back(name);
  }
  return left;
}

// An exporter port in use is refused before the run writes anything: a rerun
// in the same directory then starts cleanly.
TEST_F(DistributedTest, ABusyExporterPortIsRefusedBeforeAnythingIsWritten) {
  const int busy = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(busy, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(
      ::bind(busy, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  ASSERT_EQ(::listen(busy, 1), 0);
  socklen_t length = sizeof(address);
  ASSERT_EQ(::getsockname(busy, reinterpret_cast<sockaddr*>(&address), &length),
            0);
  const std::string port = std::to_string(ntohs(address.sin_port));
  EXPECT_NE(Run("exported", 1, "--prometheus 127.0.0.1:" + port), 0);
  ::close(busy);
  std::ifstream log(root_ / "exported.log");
  const std::string text((std::istreambuf_iterator<char>(log)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(
      text.find("--prometheus: cannot serve metrics on 127.0.0.1:" + port),
      std::string::npos)
      << text;
  EXPECT_FALSE(std::filesystem::exists(root_ / "exported" / "metrics.csv"));
  EXPECT_FALSE(
      std::filesystem::exists(root_ / "exported" / "launch_config.txt"));
  EXPECT_EQ(Run("exported", 1), 0);
}

// A stop between an iteration's rows and its checkpoint leaves rows the
// resumed run writes again: the resume trims every per-iteration file, so
// that each iteration is in each once.
TEST_F(DistributedTest, AResumeTrimsEveryFileOfTheRun) {
  ASSERT_EQ(Run("stopped", 2, "--set iterations=2"), 0);
  // As if the run had stopped after writing iteration 2's rows but before
  // its checkpoint: copies of iteration 1's rows, renumbered.
  for (const char* file : {"metrics.csv", "status.csv", "actors.csv"}) {
    const auto rows = ReadCsv(root_ / "stopped" / file);
    ASSERT_GE(rows.size(), 2u) << file;
    std::ofstream out(root_ / "stopped" / file, std::ios::app);
    for (const auto& row : rows) {
      if (row.empty() || row[0] != "1") continue;
      out << "2";
      for (size_t c = 1; c < row.size(); ++c) out << "," << row[c];
      out << "\n";
    }
  }
  const std::string resume = "timeout 120 " + std::string(REMPS_BIN_DIR) +
                             "/remps run " + (root_ / "config.txt").string() +
                             " --resume " + (root_ / "stopped").string() +
                             " --actors 2 --domain " + ReserveTestDomainText() +
                             " > " + (root_ / "resume.log").string() + " 2>&1";
  ASSERT_EQ(std::system(resume.c_str()), 0);
  for (const char* file : {"metrics.csv", "status.csv", "actors.csv"}) {
    const auto rows = ReadCsv(root_ / "stopped" / file);
    std::map<std::string, int> times;  // rows per iteration
    for (size_t r = 1; r < rows.size(); ++r) ++times[rows[r][0]];
    const int per_iteration = std::string(file) == "actors.csv" ? 2 : 1;
    EXPECT_EQ(times, (std::map<std::string, int>{{"0", per_iteration},
                                                 {"1", per_iteration},
                                                 {"2", per_iteration},
                                                 {"3", per_iteration}}))
        << file;
  }
}

// One run per run directory: while a process holds the directory (here this
// test), a run, a distributed run and a resume of it are refused, naming the
// holder, before any file of theirs is written.
TEST_F(DistributedTest, ARunDirectoryInUseIsRefusedBeforeAnythingIsWritten) {
  const std::filesystem::path busy = root_ / "busy";
  {
    auto held = RunDirLock::Acquire(busy);
    ASSERT_TRUE(held.has_value()) << held.error().message();
    const std::string holder =
        "is in use by process " + std::to_string(getpid());
    // `remps run CONFIG ARGS`'s verdict: "refused" naming the holder, or
    // what it said instead.
    auto refused = [&](const std::string& args) {
      const std::filesystem::path log_path = root_ / "busy.log";
      const std::string command =
          "timeout 120 " + std::string(REMPS_BIN_DIR) + "/remps run " +
          (root_ / "config.txt").string() + " " + args + " --domain " +
          ReserveTestDomainText() + " > " + log_path.string() + " 2>&1";
      if (std::system(command.c_str()) == 0) return std::string("ran");
      std::ifstream log(log_path);
      const std::string text((std::istreambuf_iterator<char>(log)),
                             std::istreambuf_iterator<char>());
      return text.find(holder) != std::string::npos ? std::string("refused")
                                                    : text;
    };
    EXPECT_EQ(refused("--actors 0 --out " + busy.string()), "refused");
    EXPECT_EQ(refused("--actors 1 --out " + busy.string()), "refused");
    EXPECT_EQ(refused("--actors 1 --resume " + busy.string()), "refused");
    EXPECT_EQ(refused("--actors 0 --resume " + busy.string()), "refused");
    std::vector<std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(busy))
      files.push_back(entry.path().filename().string());
    EXPECT_EQ(files, std::vector<std::string>{"run.lock"});
  }
  EXPECT_EQ(Run("busy", 1), 0);  // released with its holder
  EXPECT_EQ(Metrics("busy").size(), 5u);
}

TEST_F(DistributedTest, OneAndThreeActorsReproduceTheInProcessRunExactly) {
  ASSERT_EQ(Run("in-process", 0), 0);
  ASSERT_EQ(Run("one-actor", 1), 0);
  ASSERT_EQ(Run("three-actors", 3), 0);
  const auto reference = Metrics("in-process");
  ASSERT_EQ(reference.size(), 5u);  // header + 4 iterations
  EXPECT_EQ(Metrics("one-actor"), reference);
  EXPECT_EQ(Metrics("three-actors"), reference);
  // The configurator applied and recorded one configuration per iteration.
  const auto history = ReadCsv(root_ / "three-actors" / "configurations.csv");
  ASSERT_EQ(history.size(), 5u);
  EXPECT_EQ(history[1][1], "applied");
}

// The suite's one case at scale: 256 rollout workers in 4 actor processes,
// stepping an environment that waits 1 ms a step, reproduce the in-process run
// — whose steps do not wait: waiting never changes what is simulated — with
// no process failing and none of the run's files left in /dev/shm. The sweep
// over N is deploy/bench/scale.sh.
TEST_F(DistributedTest,
       TwoHundredFiftySixWaitingWorkersReproduceTheInProcessRun) {
  std::ofstream(root_ / "config.txt") << R"(
    name: "latency-256"
    environment { registered { name: "latency" } }
    policy { linear_softmax {} }
    algorithm { remps { epsilon: 0.01 projection: PROJECTION_STATE_KERNEL } }
    transitions_per_iteration: 51200
    iterations: 2
    seed: 3
  )";
  ASSERT_EQ(Run("in-process", 0,
                "--set environment.registered.params.step_wait_ms=0"),
            0);
  ASSERT_EQ(Run("workers", 4,
                "--workers-per-actor 64 "
                "--set environment.registered.params.step_wait_ms=1"),
            0)
      << Read(root_ / "workers.log");
  const std::string log = Read(root_ / "workers.log");
  EXPECT_NE(log.find("4 actors with 256 rollout workers joined"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("before the run ended"), std::string::npos) << log;
  const auto reference = Metrics("in-process");
  ASSERT_EQ(reference.size(), 3u);  // header + 2 iterations
  EXPECT_EQ(Metrics("workers"), reference);
  EXPECT_EQ(DomainFilesInShm(std::stoi(last_domain_)),
            std::vector<std::string>{});
}

TEST_F(DistributedTest, AnEpisodeBudgetIsReproducedByTwoActors) {
  // G(PO)MDP on the cart-pole with the thesis's kind of budget: whole episodes,
  // however long they are.
  std::ofstream(root_ / "config.txt") << R"(
    name: "episodes"
    environment { cartpole {} initial_omega: 8 }
    policy { linear_softmax {} }
    algorithm { gpomdp { learning_rate: 0.01 } }
    episodes_per_iteration: 40
    iterations: 3
    seed: 5
  )";
  ASSERT_EQ(Run("episodes-in-process", 0), 0);
  ASSERT_EQ(Run("episodes-two-actors", 2), 0);
  const auto reference = Metrics("episodes-in-process");
  ASSERT_EQ(reference.size(), 4u);  // header + 3 iterations
  size_t episodes_column = 0;
  while (reference[0][episodes_column] != "episodes") ++episodes_column;
  for (size_t k = 1; k < reference.size(); ++k)
    EXPECT_EQ(reference[k][episodes_column], "40");
  EXPECT_EQ(Metrics("episodes-two-actors"), reference);
}

}  // namespace
}  // namespace remps
